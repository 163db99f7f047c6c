//! `virial fof SNAPSHOT -o GROUPS.h5 [--linking-length 0.2] [--min-members 20]
//! [--types 1] [--linking-length-abs L]`: friends-of-friends groups of a
//! snapshot with GADGET-4's fof_tab names (docs/interface.md §8,
//! docs/physics.md §20).
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "core/errors.hpp"
#include "core/gadget_units.hpp"
#include "cosmology/background.hpp"
#include "halo/fof.hpp"
#include "halo/group_file.hpp"
#include "halo/groups.hpp"
#include "io/snapshot.hpp"

namespace virial::app {
namespace {

struct FofOptions {
  std::string in, out;
  double b = 0.2;      //!< linking length in units of the mean spacing
  double b_abs = 0.0;  //!< absolute linking length [L]; 0 = from b
  long long min_members = 20;
  std::vector<int> types = {1};
};

//! 200 rho_crit(a) a^3 in the file's comoving units (lengths L/h, masses
//! M/h: H0 = 100 km/s/Mpc there). Files without units (all factors 1) are
//! taken to be in GADGET units (kpc/h, 1e10 Msun/h, km/s).
double so_density(const io::SnapshotMeta& m) {
  const UnitSystem u = m.units.is_code_units() ? gadget_units() : m.units;
  cosmology::CosmologyParams c;
  c.omega_m = m.omega0, c.omega_lambda = m.omega_lambda;
  const cosmology::Background background(c, u.hubble_100());
  const double a = m.time;
  return 200.0 * background.critical_density(u.gravitational_constant()) * c.e2_of_a(a) * a * a * a;
}

void run_fof(const FofOptions& o) {
  if (!(o.b > 0) || !std::isfinite(o.b))
    throw InputError("fof: --linking-length must be > 0 (in units of the mean spacing)");
  if (!(o.b_abs >= 0) || !std::isfinite(o.b_abs))
    throw InputError("fof: --linking-length-abs must be > 0");
  if (o.min_members < 2 || o.min_members > (1LL << 31))
    throw InputError("fof: --min-members must be at least 2");
  bool want[2] = {false, false};
  for (int t : o.types) {
    if (t < 0 || t > 1)
      throw InputError("fof: --types " + std::to_string(t) +
                       " is not 0 (gas) or 1 (collisionless; other codes' types 2-5 are read "
                       "as 1)");
    want[t] = true;
  }
  const io::FileSummary summary = io::inspect(o.in);
  if (summary.dimension != 3)
    throw InputError("fof: '" + o.in + "' has Dimension = " + std::to_string(summary.dimension) +
                     "; friends-of-friends needs a 3D file");
  const io::Loaded<3> f = io::read_particles<3>(o.in);
  const auto& s = f.store;
  const bool cosmological = f.meta.omega0 > 0;
  std::size_t linked_of_type[2] = {0, 0};
  halo::Particles p;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const int type = s.type[i] == ParticleType::Gas ? 0 : 1;
    if (!want[type]) continue;
    ++linked_of_type[type];
    p.pos.push_back(s.pos[i]);
    p.vel.push_back(s.vel[i]);
    p.mass.push_back(s.mass[i]);
    p.potential.push_back(s.potential[i]);
    p.id.push_back(s.id[i]);
  }
  if (p.pos.empty()) throw InputError("fof: '" + o.in + "' has no particles of the --types given");
  double link = o.b_abs;
  if (link == 0) {
    if (!f.box.periodic)
      throw InputError("fof: '" + o.in +
                       "' has open boundaries (BoxSize = 0): give --linking-length-abs L");
    // The mean spacing of the primary type alone, as GADGET-4's
    // FOF_PRIMARY_LINK_TYPES (fof_get_comoving_linking_length): the
    // collisionless particles (type 1) when linked, else the gas.
    const std::size_t n_primary = linked_of_type[1] > 0 ? linked_of_type[1] : linked_of_type[0];
    const double volume = f.box.size[0] * f.box.size[1] * f.box.size[2];
    link = o.b * std::cbrt(volume / double(n_primary));
  }
  if (f.box.periodic && 2.0 * link >= f.box.size.minCoeff())
    throw InputError("fof: the linking length " + std::to_string(link) +
                     " is not below half the box side");
  const double t0 = omp_get_wtime();
  const std::vector<std::uint32_t> labels = halo::fof_labels(p.pos, f.box, link);
  const double t1 = omp_get_wtime();
  halo::GroupOptions go;
  go.min_members = static_cast<std::size_t>(o.min_members);
  go.vel_factor = cosmological ? std::sqrt(f.meta.time) : 1.0;
  go.so_density = cosmological ? so_density(f.meta) : 0.0;
  // Softening of the groups' own potential (used when the file has none).
  go.softening = f.meta.softening > 0 ? f.meta.softening : link / 4.0;
  const std::vector<halo::Group> groups = halo::measure_groups(p, labels, f.box, go, s.pos, s.mass);
  const double t2 = omp_get_wtime();
  halo::CatalogueHeader h;
  h.time = f.meta.time;
  h.redshift = f.meta.redshift;
  h.box_size = f.box.periodic ? f.box.size[0] : 0.0;
  h.omega0 = f.meta.omega0;
  h.omega_lambda = f.meta.omega_lambda;
  h.hubble_param = f.meta.hubble_param;
  h.linking_length = link;
  h.spherical_overdensity = cosmological;
  h.units = f.meta.units;
  halo::write_catalogue(o.out, h, groups);
  std::printf(
      "virial fof: %zu particles, linking length %g, %zu groups of >= %lld members "
      "(linking %.2f s, properties %.2f s)\n",
      p.pos.size(), link, groups.size(), o.min_members, t1 - t0, t2 - t1);
  if (!groups.empty()) {
    const halo::Group& g = groups.front();
    std::printf("largest: %u particles, mass %g at (%g, %g, %g)", g.len, g.mass, g.pos[0], g.pos[1],
                g.pos[2]);
    if (cosmological) std::printf(", M200c %g, R200c %g", g.m200, g.r200);
    std::printf("\n");
  }
  std::printf("wrote %s\n", o.out.c_str());
}

}  // namespace

void add_fof_command(CLI::App& root) {
  auto* cmd = root.add_subcommand(
      "fof",
      "Friends-of-friends groups of a snapshot (GADGET-4 fof_tab names; with cosmology also "
      "M200c and R200c around each group's potential minimum)");
  auto o = std::make_shared<FofOptions>();
  cmd->add_option("SNAPSHOT", o->in, "Snapshot (HDF5 or GADGET binary)")->required();
  cmd->add_option("-o,--output", o->out, "Group catalogue (HDF5)")->required();
  cmd->add_option("--linking-length", o->b,
                  "b: link particles closer than or at b (BoxSize^3 / N)^(1/3), N the number of "
                  "type-1 particles when --types has 1 (GADGET-4's primary type), else of the gas "
                  "(default 0.2)");
  cmd->add_option("--linking-length-abs", o->b_abs,
                  "Absolute linking length (required for open boundaries; overrides b)");
  cmd->add_option("--min-members", o->min_members, "Smallest group kept (default 20)");
  cmd->add_option("--types", o->types,
                  "Particle types linked: 0 gas, 1 collisionless, e.g. 1 or 0,1 (default 1)")
      ->delimiter(',');
  cmd->callback([o] { run_fof(*o); });
}

}  // namespace virial::app
