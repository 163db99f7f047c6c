//! `virial info FILE`: format, dimension, counts, time, box, fields with
//! shapes and units, mass range and energies of any file virial can read.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <limits>
#include <string>

#include "app/commands.hpp"
#include "core/errors.hpp"
#include "io/snapshot.hpp"

namespace virial::app {

namespace {

std::string fmt(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

template <int Dim>
void print_particles(const std::string& path, bool has_potential) {
  const auto in = io::read_particles<Dim>(path);
  const auto& s = in.store;
  double m_min = std::numeric_limits<double>::infinity(), m_max = 0, m_tot = 0;
  double e_kin = 0, e_int = 0, e_pot = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    m_min = std::min(m_min, s.mass[i]);
    m_max = std::max(m_max, s.mass[i]);
    m_tot += s.mass[i];
    e_kin += 0.5 * s.mass[i] * s.vel[i].squaredNorm();
    if (s.type[i] == ParticleType::Gas) e_int += s.mass[i] * s.u[i];
    e_pot += 0.5 * s.mass[i] * s.potential[i];
  }
  std::cout << "validated:   " << s.size()
            << " particles (finite, masses > 0, u >= 0, unique IDs)\n";
  if (s.size() > 0)
    std::cout << "mass:        total " << fmt(m_tot) << ", min " << fmt(m_min) << ", max "
              << fmt(m_max) << "\n";
  std::cout << "E_kin:       " << fmt(e_kin) << "   (sum 1/2 m v^2)\n";
  std::cout << "E_int:       " << fmt(e_int) << "   (sum m u over gas)\n";
  const bool computed =
      std::any_of(s.potential.begin(), s.potential.end(), [](double x) { return x != 0; });
  if (has_potential && computed)
    std::cout << "E_pot:       " << fmt(e_pot) << "   (1/2 sum m Phi, from Potential)\n";
  else if (has_potential)
    std::cout << "E_pot:       (Potential is all zero: not computed; run `virial forces`)\n";
  else
    std::cout << "E_pot:       (no Potential dataset; run `virial forces` to compute it)\n";
}

void info(const std::string& path) {
  const io::FileSummary f = io::inspect(path);
  std::cout << "file:        " << path << "\n";
  if (f.num_files > 1)
    std::cout << "files:       " << f.num_files
              << " (NumFilesPerSnapshot; counts and fields of all of them)\n";
  std::cout << "format:      " << f.format << "\n";
  std::cout << "dimension:   " << f.dimension << "\n";
  std::cout << "particles:  ";
  for (int t = 0; t < 6; ++t)
    if (f.count[t] > 0 || t < 2)
      std::cout << " type " << t
                << (t == 0   ? " (gas)"
                    : t == 1 ? " (collisionless)"
                    : t == 3 ? " (sinks, if AccretionRadius)"
                    : t == 4 ? " (stars)"
                             : "")
                << ": " << f.count[t]
                << (f.mass_table[t] > 0 ? " [MassTable " + fmt(f.mass_table[t]) + "]" : "") << ";";
  std::cout << "\n";
  std::cout << "time:        " << fmt(f.time) << "\n";
  std::cout << "redshift:    " << fmt(f.redshift) << "\n";
  if (f.omega0 > 0)
    std::cout << "cosmology:   Omega0 " << fmt(f.omega0) << ", OmegaLambda " << fmt(f.omega_lambda)
              << ", HubbleParam " << fmt(f.hubble_param) << "\n";
  if (f.box_size > 0) {
    std::cout << "box:         periodic, sides";
    for (int d = 0; d < f.dimension; ++d) std::cout << " " << fmt(f.box_sides[d]);
    std::cout << "\n";
  } else {
    std::cout << "box:         open boundaries (BoxSize = 0)\n";
  }
  if (f.softening > 0) std::cout << "softening:   " << fmt(f.softening) << "\n";
  std::cout << "units (cgs): length " << fmt(f.units.length_in_cm) << " cm, mass "
            << fmt(f.units.mass_in_g) << " g, time " << fmt(f.units.time_in_s()) << " s\n";
  std::cout << "fields:\n";
  bool has_potential = false;
  for (const auto& d : f.datasets) {
    std::string shape;
    for (std::size_t k = 0; k < d.dims.size(); ++k)
      shape += (k ? " x " : "") + std::to_string(d.dims[k]);
    std::cout << "  " << d.group << "/" << d.name << "  " << shape << "  " << d.type
              << (d.units.empty() ? "" : "  [" + d.units + "]") << "\n";
    if (d.name == "Potential") has_potential = true;
  }
  switch (f.dimension) {
    case 1:
      print_particles<1>(path, has_potential);
      break;
    case 2:
      print_particles<2>(path, has_potential);
      break;
    default:
      print_particles<3>(path, has_potential);
      break;
  }
}

}  // namespace

void add_info_command(CLI::App& root) {
  auto* cmd = root.add_subcommand(
      "info",
      "Print format, dimension, particle counts, time, box, fields (shapes, units), "
      "mass range and energies of a snapshot or IC file (HDF5 or GADGET binary)");
  auto file = std::make_shared<std::string>();
  cmd->add_option("FILE", *file, "snapshot or IC file")->required();
  cmd->callback([file] { info(*file); });
}

}  // namespace virial::app
