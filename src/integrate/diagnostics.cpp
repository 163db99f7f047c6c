#include "integrate/diagnostics.hpp"

#include <Eigen/Geometry>
#include <cerrno>
#include <cstring>

#include "core/errors.hpp"

namespace virial::integrate {

template <int Dim>
Conserved measure(const ParticleStore<Dim>& s) {
  Conserved c;
  const bool gas = s.has_gas_fields();
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double m = s.mass[i];
    const Vec3 x = to_vec3<Dim>(s.pos[i]);
    const Vec3 v = to_vec3<Dim>(s.vel[i]);
    c.E_kin += 0.5 * m * v.squaredNorm();
    c.E_pot += 0.5 * m * s.potential[i];
    if (gas && s.type[i] == ParticleType::Gas) c.E_int += m * s.u[i];
    const Vec3 mom = m * v;
    const Vec3 ang = x.cross(mom);
    for (int k = 0; k < 3; ++k) {
      c.p[k] += mom[k];
      c.L[k] += ang[k];
    }
  }
  return c;
}

template Conserved measure<1>(const ParticleStore<1>&);
template Conserved measure<2>(const ParticleStore<2>&);
template Conserved measure<3>(const ParticleStore<3>&);

StatisticsLog::StatisticsLog(const std::string& path, bool append) : path_(path) {
  file_ = std::fopen(path.c_str(), append ? "a" : "w");
  if (!file_) {
    throw RuntimeFailure("cannot open '" + path + "' for writing: " + std::strerror(errno) +
                         " (check that the output directory is writable)");
  }
  if (!append) {
    std::fprintf(file_, "# step time dt E_kin E_int E_pot E_tot p_x p_y p_z L_x L_y L_z wall\n");
    std::fflush(file_);
  }
}

StatisticsLog::~StatisticsLog() {
  if (file_) std::fclose(file_);
}

void StatisticsLog::write(std::uint64_t step, double time, double dt, const Conserved& c,
                          double wall) {
  const int n = std::fprintf(
      file_, "%llu %.17g %.17g %.17g %.17g %.17g %.17g %.10e %.10e %.10e %.10e %.10e %.10e %.3f\n",
      static_cast<unsigned long long>(step), time, dt, c.E_kin, c.E_int, c.E_pot, c.E_tot(), c.p[0],
      c.p[1], c.p[2], c.L[0], c.L[1], c.L[2], wall);
  if (n < 0 || std::fflush(file_) != 0) {
    throw RuntimeFailure("writing '" + path_ + "' failed: " + std::strerror(errno) +
                         " (is the disk full?)");
  }
}

}  // namespace virial::integrate
