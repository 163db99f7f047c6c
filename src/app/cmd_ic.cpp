//! `virial ic PROBLEM [options] -o FILE.h5`: writes initial conditions of one
//! of the generators in ics/ (docs/interface.md §3). Prints the actual particle count and a
//! one-line description of the layout.
//!
//! Every option is declared once, in ic::options() (app/ic_options.cpp): its
//! name, its meaning and, for each problem that takes it, the member of that
//! problem's options struct it sets (whose default value is the option's
//! default there). The CLI11 registration, the --help lines, the
//! per-problem help with defaults and the "does not apply" check are
//! generated from that table; problems() adds each problem's description
//! and generator.
#include <cstdint>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "app/commands.hpp"
#include "app/galaxy_snapshot.hpp"
#include "app/ic_options.hpp"
#include "core/errors.hpp"
#include "core/gadget_units.hpp"
#include "core/units.hpp"
#include "ics/alfven_wave.hpp"
#include "ics/boss_bodenheimer.hpp"
#include "ics/brio_wu.hpp"
#include "ics/cosmo/cosmo_ic.hpp"
#include "ics/disk_galaxy.hpp"
#include "ics/evrard.hpp"
#include "ics/field_loop.hpp"
#include "ics/gresho.hpp"
#include "ics/kelvin_helmholtz.hpp"
#include "ics/orszag_tang.hpp"
#include "ics/plummer.hpp"
#include "ics/sedov.hpp"
#include "ics/sod.hpp"
#include "ics/turbulent_sphere.hpp"
#include "ics/uniform.hpp"
#include "io/snapshot.hpp"

namespace virial::app {
namespace {

using ic::AlfvenWaveCli;
using ic::BrioWuCli;
using ic::FieldLoopCli;
using ic::Member;
using ic::MemberValue;
using ic::Option;
using ic::options;
using ic::PlummerCli;
using ic::Sets;
using ic::SodCli;
using ic::UniformCli;

//! Where CLI11 stores an option's value; one slot per option name.
struct Slot {
  double real = 0;
  bool flag = false;
  int integer = 0;
  std::string text;
};

//! The parsed command line.
struct Parsed {
  std::string problem, output;
  long long n_raw = 0;  //!< as given: CLI11 would wrap a negative value into size_t
  std::size_t n = 0;    //!< validated n_raw
  std::uint64_t seed = 1;
  std::map<std::string, Slot, std::less<>> slots;
};

std::string number_text(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

//! A problem: its name, its description for --help, and, made from the
//! problem's options struct, which options it takes, their defaults and how
//! to run it.
struct Problem {
  std::string_view name;
  std::string_view summary;  //!< lines of --help text (the options are added)
  std::function<bool(const Option&)> takes;
  std::function<std::string(const Option&)> default_text;  //!< "" for a flag
  std::size_t default_n;
  std::function<void(const Parsed&, const CLI::App&)> run;
};

//! A Problem for the options struct O (with members n and seed), whose
//! members the options set through Sets::*which, written by `generate`.
template <class O>
Problem make_problem(std::string_view name, Member<O> Sets::*which,
                     void (*generate)(const O&, const std::string& output),
                     std::string_view summary) {
  if (summary.starts_with('\n')) summary.remove_prefix(1);
  Problem p{name, summary, {}, {}, O{}.n, {}};
  p.takes = [which](const Option& opt) { return (opt.sets.*which).index() != 0; };
  p.default_text = [which](const Option& opt) {
    static const O defaults{};
    return std::visit(
        [&](auto member) -> std::string {
          if constexpr (std::is_same_v<decltype(member), std::monostate>) {
            return "";
          } else {
            using T = typename MemberValue<decltype(member)>::type;
            if constexpr (std::is_same_v<T, bool>) {
              return "";
            } else if constexpr (std::is_same_v<T, std::string> ||
                                 std::is_same_v<T, std::optional<double>>) {
              const T& value = defaults.*member;
              if constexpr (std::is_same_v<T, std::string>) {
                if (!value.empty()) return value;
              } else {
                if (value) return number_text(*value);
              }
              return std::string(opt.zero_means);
            } else {
              const T value = defaults.*member;
              if (value == 0 && !opt.zero_means.empty()) return std::string(opt.zero_means);
              return number_text(value);
            }
          }
        },
        opt.sets.*which);
  };
  p.run = [which, generate](const Parsed& in, const CLI::App& cmd) {
    O o{};
    if (in.n) o.n = in.n;
    o.seed = in.seed;
    for (const Option& opt : options()) {
      if (cmd.count(std::string(opt.name)) == 0) continue;
      const Slot& s = in.slots.find(opt.name)->second;
      std::visit(
          [&](auto member) {
            if constexpr (!std::is_same_v<decltype(member), std::monostate>) {
              auto& field = o.*member;
              using T = typename MemberValue<decltype(member)>::type;
              if constexpr (std::is_same_v<T, bool>)
                field = s.flag;
              else if constexpr (std::is_same_v<T, int>)
                field = s.integer;
              else if constexpr (std::is_same_v<T, std::string>)
                field = s.text;
              else
                field = s.real;
            }
          },
          opt.sets.*which);
    }
    generate(o, in.output);
  };
  return p;
}

// --- running a generator ---

template <int Dim>
void write(const std::string& output, std::size_t requested, const ics::InitialConditions<Dim>& ic,
           const UnitSystem& units = {}) {
  io::SnapshotMeta meta;
  meta.units = units;
  meta.softening = ic.softening;
  meta.gamma = ic.gamma;  // the units of the Entropy field depend on it
  io::write_snapshot<Dim>(output, ic.store, ic.box, meta);
  std::cout << "N = " << ic.store.size() << " (requested " << requested << ")\n"
            << ic.description << "\nwrote " << output << "\n";
}

//! Writes make(std::integral_constant<int, D>{}) (an InitialConditions<D>)
//! for D = dim = 1, 2 or 3; `problem` and `allowed` word the error otherwise.
template <class Make>
void write_in_dim(int dim, const std::string& problem, const std::string& allowed,
                  std::size_t requested, const std::string& out, Make&& make) {
  const auto go = [&](auto d) { write<decltype(d)::value>(out, requested, make(d)); };
  if (dim == 1)
    go(std::integral_constant<int, 1>{});
  else if (dim == 2)
    go(std::integral_constant<int, 2>{});
  else if (dim == 3)
    go(std::integral_constant<int, 3>{});
  else
    throw InputError("ic " + problem + ": --dim " + std::to_string(dim) +
                     " is not allowed (allowed: " + allowed + ")");
}

//! The generator of a 3D problem whose ics function is `make`.
template <class O, ics::InitialConditions<3> (*make)(const O&)>
void generate_3d(const O& o, const std::string& out) {
  write<3>(out, o.n, make(o));
}

//! The generator of a 2D problem whose ics function is `make`.
template <class O, ics::InitialConditions<2> (*make)(const O&)>
void generate_2d(const O& o, const std::string& out) {
  write<2>(out, o.n, make(o));
}

void generate_uniform(const UniformCli& o, const std::string& out) {
  write_in_dim(o.dim, "uniform", "1, 2, 3", o.n, out,
               [&](auto d) { return ics::uniform<decltype(d)::value>(o); });
}

void generate_sod(const SodCli& o, const std::string& out) {
  // Dim 2 reaches ics::sod, which refuses it with the reason.
  write_in_dim(o.dim, "sod", "1, 2, 3 for uniform; 1, 3 for sod", o.n, out,
               [&](auto d) { return ics::sod<decltype(d)::value>(o); });
}

void generate_brio_wu(const BrioWuCli& o, const std::string& out) {
  // Dim 2 reaches the tube, which refuses it with the reason.
  write_in_dim(o.dim, "brio-wu", "1, 3", o.n, out,
               [&](auto d) { return ics::brio_wu<decltype(d)::value>(o); });
}

void generate_alfven_wave(const AlfvenWaveCli& o, const std::string& out) {
  write_in_dim(o.dim, "alfven-wave", "1, 2, 3", o.n, out,
               [&](auto d) { return ics::alfven_wave<decltype(d)::value>(o); });
}

void generate_field_loop(const FieldLoopCli& o, const std::string& out) {
  // Dim 1 reaches ics::field_loop, which refuses it with the reason.
  write_in_dim(o.dim, "field-loop", "2, 3", o.n, out,
               [&](auto d) { return ics::field_loop<decltype(d)::value>(o); });
}

void generate_plummer(const PlummerCli& o, const std::string& output) {
  if (!(o.softening >= 0)) throw InputError("ic plummer: --softening must be >= 0");
  ics::InitialConditions<3> ic;
  ic.store = ics::plummer(o.n, o.seed, o.G, o.mass, o.scale, o.r_max);
  ic.box = Box<3>::open();
  ic.softening = o.softening;
  std::ostringstream d;
  d << "plummer: N = " << ic.store.size() << " collisionless, G = " << o.G << ", M = " << o.mass
    << ", a = " << o.scale << ", r < " << o.r_max << " a, seed " << o.seed << ", open boundaries";
  if (ic.softening > 0) d << ", softening " << ic.softening;
  ic.description = d.str();
  write<3>(output, o.n, ic);
}

//! Writes `virial ic cosmo` in GADGET units (kpc/h, 1e10 Msun/h, km/s; /Units
//! without h) with Time = a, Redshift and the cosmology attributes.
void generate_cosmo(const ics::cosmo::CosmoOptions& o, const std::string& output) {
  const ics::cosmo::CosmoIc c = ics::cosmo::cosmo(o);
  io::SnapshotMeta meta;
  meta.time = c.a;
  meta.redshift = o.z_start;
  meta.softening = c.ic.softening;
  meta.gamma = c.ic.gamma;
  meta.units = gadget_units();
  meta.omega0 = c.cosmology.omega_m;
  meta.omega_lambda = c.cosmology.omega_lambda;
  meta.hubble_param = c.cosmology.h;
  io::write_snapshot<3>(output, c.ic.store, c.ic.box, meta);
  std::cout << "N = " << c.ic.store.size() << " (grid " << o.grid << "^3"
            << (o.omega_b > 0 ? " x 2" : "") << ")\n"
            << c.ic.description << "\nwrote " << output << "\n";
}

//! Writes `virial ic boss-bodenheimer` with its physical /Units.
void generate_boss_bodenheimer(const ics::BossBodenheimerOptions& o, const std::string& out) {
  write<3>(out, o.n, ics::boss_bodenheimer(o), ics::kBossBodenheimerUnits);
}

//! Writes `virial ic disk` with its physical /Units and GADGET's types 0-3.
void generate_disk(const ics::DiskGalaxyOptions& o, const std::string& out) {
  const ics::DiskGalaxyIc g = ics::disk_galaxy(o);
  io::SnapshotMeta meta;
  meta.units = ics::kDiskGalaxyUnits;
  meta.softening = g.ic.softening;
  meta.gamma = g.ic.gamma;
  write_galaxy_snapshot(out, g.ic.store, g.count, meta);
  std::cout << "N = " << g.ic.store.size() << " (requested " << o.n << ")\n"
            << g.ic.description << "\nwrote " << out << "\n";
}

// --- the problems ---

const std::vector<Problem>& problems() {
  using E = ics::EvrardOptions;
  using X = ics::SedovOptions;
  using T = ics::TurbulentSphereOptions;
  using G = ics::GreshoOptions;
  using K = ics::KelvinHelmholtzOptions;
  using O = ics::OrszagTangOptions;
  static const std::vector<Problem> list = {
      make_problem<E>("evrard", &Sets::evrard, generate_3d<E, ics::evrard>, R"(
Evrard collapse: M = R = G = 1, rho = 1/(2 pi r), v = 0 (u in G M / R); lattice
(or --glass) in the unit sphere with radii r -> r^1.5; N is the nearest count a
lattice gives. Open box; --softening is stored as Header/Softening.)"),
      make_problem<SodCli>("sod", &Sets::sod, generate_sod, R"(
Sod tube, (rho, P) = (1, 1) for x in [0,1), (0.125, 0.1) for x in [1,2), periodic
length 2 (main interface x = 1 = standard x0 0.5 shifted by +0.5), equal masses.
--dim 1: lattices of spacing a and 8a; --dim 3: tube [0,2) x [0,w)^2, lattices
a and 2a (or glasses), w near --width, at least 5 right spacings.)"),
      make_problem<X>("sedov", &Sets::sedov, generate_3d<X, ics::sedov>, R"(
3D blast: periodic box [0,L)^3 of uniform gas, lattice or --glass; --energy is
given as internal energy to the ~N_ngb particles nearest the centre
(cubic-kernel weights, h of --n-ngb neighbours).)"),
      make_problem<PlummerCli>("plummer", &Sets::plummer, generate_plummer, R"(
Plummer sphere of collisionless particles (Aarseth, Henon & Wielen 1974),
truncated at --r-max a; open box.)"),
      make_problem<UniformCli>("uniform", &Sets::uniform, generate_uniform, R"(
periodic box [0,L)^D of uniform gas at rest: cubic lattice with the nearest k^D
to --n, or a relaxed glass of exactly --n (--glass).)"),
      make_problem<ics::cosmo::CosmoOptions>("cosmo", &Sets::cosmo, generate_cosmo, R"(
Cosmological box (GADGET units kpc/h, 1e10 Msun/h, km/s; Time = a): --grid^3 dark
matter particles (and as many gas particles, offset by half a cell, when
--omega-b > 0) at cell centres or on a tiled --glass, displaced by Zel'dovich or
2LPT from a Gaussian field (FFTW) of the Eisenstein & Hu (1998) no-wiggle
spectrum or a --power table; velocities from the growth rates. --seed sets the
field (the same for any thread count).)"),
      make_problem<T>("turbulent-sphere", &Sets::turbulent, generate_3d<T, ics::turbulent_sphere>,
                      R"(
Uniform gas sphere (G = 1, lattice or --glass cut to r < R) with a Gaussian
random velocity field: |v_k|^2 ~ k^-n (3D power spectrum) on an FFT grid over
[-R,R)^3, --mode mixed (no projection) | solenoidal | compressive, interpolated
to the particles (CIC), zero net momentum, scaled to 2 E_kin / |E_pot| =
--virial-ratio with E_pot = -3/5 G M^2 / R. Open box. --seed sets the field.
--field MU: uniform B_z of mass-to-flux ratio MU x critical, code units
(G = 1, mu_0 = 1: the Gaussian-unit value / sqrt(4 pi)).)"),
      make_problem<ics::BossBodenheimerOptions>("boss-bodenheimer", &Sets::bb,
                                                generate_boss_bodenheimer, R"(
Boss-Bodenheimer test (Burkert & Bodenheimer 1993): 1 Msun, R = 5e16 cm, solid
rotation 7.2e-13 rad/s about z, rho = rho0 (1 + A cos 2 phi) by azimuthal
displacement, isothermal c_s = 1.66e4 cm/s (u = c_s^2 / (gamma - 1)). Units
(/Units): length 1e16 cm, mass 1.989e33 g, velocity 1e5 cm/s; t_ff = 10.77.
--field MU: uniform B_z in Gauss of mass-to-flux ratio MU x critical (MU = 5:
104 micro-Gauss for this R = 5e16 cm). --medium C: the cloud in a medium of
density rho0 / C and c_s^2 C times the cloud's (pressure equilibrium) filling
a periodic cube of side 4 R (cloud at its centre); the field, if any, fills
the cube. Run it with hydro.medium_sound_speed and hydro.medium_density as
the description says.)"),
      make_problem<G>("gresho", &Sets::gresho, generate_2d<G, ics::gresho>, R"(
Gresho-Chan vortex, 2D (Liska & Wendroff 2003): periodic unit box, rho = 1,
centre (0.5, 0.5), v_phi = 5r (r < 0.2), 2 - 5r (r < 0.4), 0 beyond, pressure
balancing it with P0 = 5; square lattice with the nearest k^2 to --n (128^2 =
16384). A stationary solution: run to t = 1 and compare v_phi.)"),
      make_problem<K>("kelvin-helmholtz", &Sets::kh, generate_2d<K, ics::kelvin_helmholtz>, R"(
Kelvin-Helmholtz, 2D, smooth set-up of McNally, Lyra & Passy (2012): periodic
unit box, band 1/4 < y < 3/4 of rho 2, v_x -0.5 in rho 1, v_x 0.5, transitions
of width 0.025, P = 2.5, v_y = 0.01 sin(4 pi x). Equal masses: two square
lattices (spacing a in the band, ~sqrt(2) a outside) in rows placed on the
integral of rho(y); about 3 n^2 particles for n across the band (128: --n
49152).)"),
      make_problem<ics::DiskGalaxyOptions>("disk", &Sets::disk, generate_disk, R"(
Isolated disc galaxy (Springel, Di Matteo & Hernquist 2005; kpc, Msun, km/s in
/Units; G = 4.302e-6): Hernquist halo (PartType1) of the NFW halo of --v200,
--concentration (M200 = V200^3 / (10 G H0)), exponential stellar disc
(PartType2, sech^2 layer), isothermal exponential gas disc (PartType0) in
vertical hydrostatic equilibrium, optional Hernquist bulge (PartType3); R_d
from --spin (Mo, Mao & White 1998) unless --scale-length. Velocities: Jeans
equations in the total potential (halo, bulge: isotropic Gaussian; stellar
disc: epicyclic sigma_phi, sigma_R^2 = f sigma_z^2; gas: v_c^2 + pressure
gradient). Counts not given by --n-* share --n with equal particle masses.)"),
      make_problem<AlfvenWaveCli>("alfven-wave", &Sets::alfven_wave, generate_alfven_wave, R"(
Circularly polarised Alfven wave (Toth 2000), code units (mu_0 = 1): rho = 1,
P = 0.1, gamma 5/3, B = (1, 0.1 sin 2 pi x, 0.1 cos 2 pi x), v = -(0, B_y,
B_z), an exact non-linear wave travelling along +x at v_A = 1 (period 1);
periodic box [0,1) x [0,8a)^(Dim-1), cubic lattice of spacing a, --width^(Dim-1)
per layer (--n / 8^(Dim-1) spacings per wavelength, at least 4). --dim 1 or 2:
the components out of the run's dimensions are evolved (1.5D / 2.5D MHD).)"),
      make_problem<BrioWuCli>("brio-wu", &Sets::brio_wu, generate_brio_wu, R"(
Brio & Wu (1988) MHD shock tube, code units (mu_0 = 1), gamma 2, at rest,
B_x = 0.75: (rho, P, B_y) = (1, 1, 1) for x in [0,1), (0.125, 0.1, -1) for x
in [1,2); the tube of sod (periodic length 2, lattices a and 8a in 1D, a and
2a in 3D, or glasses; 3D width near --width); B_y flips at x = 1 and at the
wrapped x = 0 = 2 (a periodic field). --dim 1: 1.5D MHD (B_y, v_y out of the
line). Compare at t = 0.1 (the two problems' fast waves meet at t = 0.136).)"),
      make_problem<O>("orszag-tang", &Sets::orszag_tang, generate_2d<O, ics::orszag_tang>, R"(
Orszag-Tang vortex, 2D, code units (mu_0 = 1; Stone et al. 2008): periodic unit
box, rho = 25/(36 pi), P = 5/(12 pi), v = (-sin 2 pi y, sin 2 pi x), B = B0
(-sin 2 pi y, sin 4 pi x), B0 = 1/sqrt(4 pi); square lattice with the nearest
k^2 to --n (k >= 5). Compare density and pressure at t = 0.5.)"),
      make_problem<FieldLoopCli>("field-loop", &Sets::field_loop, generate_field_loop, R"(
Field-loop advection, 2D (Gardiner & Stone 2005), code units (mu_0 = 1):
periodic box [0,2) x [0,1), rho = 1, P = 1, v = (2, 1) (back in place every
t = 1), B = curl(A_z e_z), A_z = A0 (R - r) for r < R around (1, 0.5), A0 =
1e-3, R = 0.3 (|B| = A0 inside, 0 outside); 2k x k square lattice, 2 k^2
nearest --n. --dim 3: a periodic slab of 6 such layers (thickness 6a), v and B
in the x-y plane.)"),
  };
  return list;
}

const Problem* find_problem(const std::string& name) {
  for (const Problem& p : problems())
    if (p.name == name) return &p;
  return nullptr;
}

//! The options every problem takes (not in the table).
bool is_common(const std::string& name) {
  return name == "--n" || name == "--seed" || name == "--output" || name == "--help" ||
         name == "PROBLEM" || name.empty();
}

//! The value type of an option, from the members it sets (the same in every problem).
enum class Kind { Real, Flag, Integer, Text };
Kind kind_of(const Option& opt) {
  Kind k = Kind::Real;
  const auto look = [&](const auto& member) {
    std::visit(
        [&](auto m) {
          if constexpr (!std::is_same_v<decltype(m), std::monostate>) {
            using T = typename MemberValue<decltype(m)>::type;
            k = std::is_same_v<T, bool>          ? Kind::Flag
                : std::is_same_v<T, int>         ? Kind::Integer
                : std::is_same_v<T, std::string> ? Kind::Text
                                                 : Kind::Real;
          }
        },
        member);
  };
  const Sets& s = opt.sets;
  look(s.uniform);
  look(s.sod);
  look(s.sedov);
  look(s.evrard);
  look(s.plummer);
  look(s.cosmo);
  look(s.turbulent);
  look(s.bb);
  look(s.gresho);
  look(s.kh);
  look(s.disk);
  look(s.alfven_wave);
  look(s.brio_wu);
  look(s.orszag_tang);
  look(s.field_loop);
  return k;
}

//! The --help text below the option list: each problem with its options and defaults.
std::string problems_help() {
  std::ostringstream o;
  o << "Problems (defaults in brackets; --seed [1] only matters with --glass, plummer, cosmo, "
       "turbulent-sphere or disk):\n";
  const auto option_line = [&](std::string_view name, std::string_view meaning,
                               const std::string& value) {
    std::string left(name);
    left.resize(std::max<std::size_t>(left.size() + 1, 16), ' ');
    o << std::string(13, ' ') << left << meaning << (value.empty() ? "" : " [" + value + "]")
      << "\n";
  };
  for (const Problem& p : problems()) {
    std::istringstream lines{std::string(p.summary)};
    std::string line;
    for (bool first = true; std::getline(lines, line); first = false)
      o << (!first              ? std::string(11, ' ')
            : p.name.size() < 9 ? "  " + std::string(p.name) + std::string(9 - p.name.size(), ' ')
                                : "  " + std::string(p.name) + "\n" + std::string(11, ' '))
        << line << "\n";
    if (p.default_n > 0) option_line("--n", "total particle count", std::to_string(p.default_n));
    for (const Option& opt : options())
      if (p.takes(opt)) option_line(opt.name, opt.meaning, p.default_text(opt));
  }
  o << "Exit status 2 on a bad problem or option, with a message naming it.";
  return o.str();
}

void run(Parsed c, const CLI::App& cmd) {
  c.n = (c.n_raw >= 1 && c.n_raw <= (1LL << 31)) ? static_cast<std::size_t>(c.n_raw) : 0;
  const Problem* problem = find_problem(c.problem);
  if (!problem) {
    std::string list;
    for (const Problem& p : problems()) list += (list.empty() ? "" : ", ") + std::string(p.name);
    throw InputError("ic: unknown PROBLEM '" + c.problem + "' (allowed: " + list + ")");
  }
  std::set<std::string> own;
  for (const Option& opt : options())
    if (problem->takes(opt)) own.insert(std::string(opt.name));
  for (const CLI::Option* opt : cmd.get_options()) {
    const std::string name = opt->get_name();
    if (opt->count() == 0 || is_common(name)) continue;
    if (!own.count(name)) {
      std::string list;
      for (const auto& a : own) list += (list.empty() ? "" : " ") + a;
      throw InputError("ic " + c.problem + ": option " + name + " does not apply (options of '" +
                       c.problem + "': --n --seed -o " + list + ")");
    }
  }
  if (cmd.count("--n") && c.n == 0)
    throw InputError("ic: --n " + std::to_string(c.n_raw) + " must be between 1 and 2^31");
  problem->run(c, cmd);
}

}  // namespace

void add_ic_command(CLI::App& root) {
  auto* cmd =
      root.add_subcommand("ic", "Write initial conditions: virial ic PROBLEM [options] -o FILE.h5");
  auto c = std::make_shared<Parsed>();
  std::string names;
  for (const Problem& p : problems()) names += (names.empty() ? "" : " | ") + std::string(p.name);
  cmd->add_option("PROBLEM", c->problem, names)->required();
  cmd->add_option("-o,--output", c->output, "output HDF5 file (layout: docs/interface.md §5)")
      ->required();
  cmd->add_option("--n", c->n_raw, "total particle count (the nearest the layout allows is used)");
  cmd->add_option("--seed", c->seed, "random seed (glasses, plummer) [1]");
  for (const Option& opt : options()) {
    std::string who;
    for (const Problem& p : problems())
      if (p.takes(opt)) who += (who.empty() ? "" : ", ") + std::string(p.name);
    const std::string name(opt.name), help = who + ": " + std::string(opt.meaning);
    Slot& slot = c->slots[name];
    const Kind kind = kind_of(opt);
    if (kind == Kind::Flag)
      cmd->add_flag(name, slot.flag, help);
    else if (kind == Kind::Integer)
      cmd->add_option(name, slot.integer, help);
    else if (kind == Kind::Text)
      cmd->add_option(name, slot.text, help);
    else
      cmd->add_option(name, slot.real, help);
  }
  cmd->footer(problems_help());
  cmd->callback([c, cmd] { run(*c, *cmd); });
}

}  // namespace virial::app
