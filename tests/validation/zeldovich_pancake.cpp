//! Zel'dovich (1970) pancake as set up by Bryan et al. (1995, Comput. Phys.
//! Commun. 89, 149): one plane wave in an Einstein-de Sitter box of side
//! 64 Mpc/h (h = 0.5, Omega_b = 0.1), caustic at z_c = 1, dark matter and
//! gas from z = 20; `virial run` with [cosmology] to a = 0.8 a_c (z = 1.5),
//! where the dark matter must lie within 3.5e-3 of the box of the analytic
//! positions x(q, a) = q - (a / a_c) sin(k q) / k and the gas velocities be
//! within 4.5 % rms of v_pec = a H(a) (x - q) (docs/physics.md §22). The run
//! continues to z = 0 (a = 2 a_c): by then the gas has shocked, and the test
//! describes the shock: a hot slab centred on the pancake plane x = 0, cold
//! gas far from it. Both SPH schemes (hydro_schemes.hpp): the comoving form
//! of the modern one's viscosity switch and conduction (docs/physics.md
//! §6.1, §25) meets the same analytic solution.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "core/units.hpp"
#include "hydro_schemes.hpp"
#include "io/snapshot.hpp"
#include "run_util.hpp"

namespace virial::validation {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Particles per side and type: 16 (2 x 32^3, Bryan et al.'s size, takes ~8x
// longer; VIRIAL_PANCAKE_GRID=32 runs it).
const int kGrid =
    std::getenv("VIRIAL_PANCAKE_GRID") ? std::atoi(std::getenv("VIRIAL_PANCAKE_GRID")) : 16;
constexpr double kBox = 64000.0;  // kpc/h
constexpr double kZStart = 20.0, kZCaustic = 1.0, kZCheck = 1.5;
constexpr double kOmegaB = 0.1;
constexpr double kH0 = 0.1;  // km/s per kpc/h

double analytic_x(double q, double a) {
  const double k = 2 * kPi / kBox;
  return q - (a * (1 + kZCaustic)) * std::sin(k * q) / k;
}

//! Peculiar velocity of the Zel'dovich solution in EdS: a H(a) times the displacement.
double analytic_v(double q, double a) {
  return a * kH0 * std::pow(a, -1.5) * (analytic_x(q, a) - q);
}

std::string write_ics(const std::string& dir) {
  const UnitSystem units{3.085678e21, 1.989e43, 1e5};
  const double G = units.gravitational_constant();
  const double rho_crit = 3 * kH0 * kH0 / (8 * kPi * G);
  const std::size_t n1 = static_cast<std::size_t>(kGrid) * kGrid * kGrid;
  const double m_total = rho_crit * kBox * kBox * kBox;  // Omega_m = 1
  const double a = 1 / (1 + kZStart);
  const double d = kBox / kGrid;
  // u of gas at 100 K: k T / ((gamma - 1) mu m_p) with mu = 1.22, in (km/s)^2.
  const double u = 1.380649e-16 * 100 / (2.0 / 3.0 * 1.22 * 1.67262e-24) / 1e10;
  ParticleStore<3> s;
  s.resize(2 * n1, true);
  for (std::size_t t = 0; t < 2; ++t) {
    const bool gas = t == 0;
    const double off = gas ? 0.5 * d : 0.0;
    for (std::size_t i = 0; i < n1; ++i) {
      const std::size_t k = t * n1 + i;
      const double q[3] = {(i % kGrid) * d + off, ((i / kGrid) % kGrid) * d + off,
                           (i / (kGrid * kGrid)) * d + off};
      double x = analytic_x(q[0], a);
      x = x < 0 ? x + kBox : (x >= kBox ? x - kBox : x);
      s.pos[k] = Vec<3>(x, q[1], q[2]);
      s.vel[k] = Vec<3>(analytic_v(q[0], a) / std::sqrt(a), 0, 0);  // sqrt(a) dx/dt
      s.acc[k].setZero();  // resize leaves Eigen vectors uninitialised; the file stores them
      s.mass[k] = m_total / n1 * (gas ? kOmegaB : 1 - kOmegaB);
      s.id[k] = k + 1;
      s.type[k] = gas ? ParticleType::Gas : ParticleType::Collisionless;
      s.u[k] = gas ? u : 0.0;
      s.h[k] = gas ? 2.0 * d : 0.0;
    }
  }
  Box<3> box;
  box.periodic = true;
  box.size = Vec<3>::Constant(kBox);
  io::SnapshotMeta meta;
  meta.time = a;
  meta.redshift = kZStart;
  meta.units = units;
  meta.omega0 = 1.0, meta.omega_lambda = 0.0, meta.hubble_param = 0.5;
  const std::string path = dir + "/ic.h5";
  io::write_snapshot<3>(path, s, box, meta);
  return path;
}

//! What the test measures of one run.
struct Pancake {
  double max_dm = 0, rms_v = 0;  //!< at a = 0.8 a_c: dark matter |x - x_ana| / L, gas rms dv / v
  double t_max = 0, hot_n = 0, centre = 0, half_width = 0, cold_far_max = 0;  //!< at z = 0
};

//! Runs the pancake with `scheme`'s [hydro] in `name` and measures it.
Pancake run_pancake(const sph::HydroParams& scheme, const std::string& name) {
  Pancake r;
  const std::string dir = fresh_dir(name);
  const std::string ic = write_ics(dir);
  std::ofstream(dir + "/params.toml")
      << "[ic]\nfile = \"" << ic << "\"\n"
      << "[time]\nz_end = 0.0\n"
      << "[output]\ndir = \"" << dir << "/out\"\nredshifts = [" << kZCheck << "]\n"
      << "[hydro]\nenabled = true\n"
      << "[gravity]\nsoftening = " << 0.05 * kBox / kGrid << "\n"
      << "[cosmology]\nenabled = true\nomega_m = 1.0\n"
      << "omega_lambda = 0.0\nomega_b = " << kOmegaB << "\nh = 0.5\n";
  EXPECT_EQ(virial("run " + dir + "/params.toml --threads 1 " + hydro_set_options(scheme)), 0);
  const auto out = io::read_particles<3>(dir + "/out/snapshot_0001.h5");
  const double a = out.meta.time;
  EXPECT_DOUBLE_EQ(a, 1 / (1 + kZCheck));
  const std::size_t n1 = static_cast<std::size_t>(kGrid) * kGrid * kGrid;
  const double d = kBox / kGrid;
  double sum_dv2 = 0, sum_v2 = 0;
  for (std::size_t k = 0; k < out.store.size(); ++k) {
    const std::size_t idx = out.store.id[k] - 1;
    const bool gas = idx < n1;
    const std::size_t i = idx % n1;
    const double off = gas ? 0.5 * d : 0.0;
    const Vec<3> q((i % kGrid) * d + off, ((i / kGrid) % kGrid) * d + off,
                   (i / (kGrid * kGrid)) * d + off);
    Vec<3> x_ana(analytic_x(q[0], a), q[1], q[2]);
    Vec<3> dx = out.store.pos[k] - x_ana;
    for (int c = 0; c < 3; ++c) dx[c] -= kBox * std::round(dx[c] / kBox);
    const double v_pec = out.store.vel[k][0] * std::sqrt(a);
    if (!gas) {
      r.max_dm = std::max(r.max_dm, dx.norm() / kBox);
    } else {
      const double v = analytic_v(q[0], a);
      sum_dv2 += (v_pec - v) * (v_pec - v);
      sum_v2 += v * v;
    }
  }
  r.rms_v = std::sqrt(sum_dv2 / sum_v2);
  std::printf(
      "%s: pancake at a = %.4f (0.8 a_c): max |x - x_ana| / L of the dark matter %.3e, "
      "gas rms velocity error %.3e\n",
      name.c_str(), a, r.max_dm, r.rms_v);

  // After the caustic (z = 0, a = 2 a_c): temperatures T = (2/3) u mu m_p / k
  // (mu = 1.22 as the ICs) against the distance from the pancake plane.
  const auto end = io::read_particles<3>(dir + "/out/snapshot_0002.h5");
  EXPECT_DOUBLE_EQ(end.meta.time, 1.0);
  const double to_kelvin = 2.0 / 3.0 * 1.22 * 1.67262e-24 / 1.380649e-16 * 1e10;
  double hot_sum = 0, hot_abs = 0;
  for (std::size_t k = 0; k < end.store.size(); ++k) {
    if (end.store.type[k] != ParticleType::Gas) continue;
    double x = end.store.pos[k][0];
    x -= kBox * std::round(x / kBox);  // signed distance from the plane x = 0 (= L)
    const double T = end.store.u[k] * to_kelvin;
    r.t_max = std::max(r.t_max, T);
    if (T > 1e6) {
      hot_sum += x, hot_abs += std::abs(x), ++r.hot_n;
    }
    if (std::abs(x) > 0.35 * kBox) r.cold_far_max = std::max(r.cold_far_max, T);
  }
  r.centre = hot_sum / r.hot_n / kBox, r.half_width = hot_abs / r.hot_n / kBox;
  std::printf(
      "%s: after the caustic (z = 0): T_max = %.3e K, %g gas particles above 1e6 K, their "
      "mean x %.2e L and mean |x| %.3f L; T_max beyond 0.35 L %.3e K\n",
      name.c_str(), r.t_max, r.hot_n, r.centre, r.half_width, r.cold_far_max);
  return r;
}

//! The description of the shock after the caustic, the same for both schemes.
void expect_shocked_slab(const Pancake& r) {
  EXPECT_GT(r.t_max, 1e7);              // infall at ~2000 km/s: T ~ 5e7 K
  EXPECT_LT(std::abs(r.centre), 0.01);  // the slab is symmetric about the plane
  EXPECT_GT(r.half_width, 0.005);       // a slab, not a sheet of particles
  EXPECT_LT(r.half_width, 0.25);        // and not the whole box
  EXPECT_LT(r.cold_far_max, 1e4);       // the gas far from the plane is still cold
}

TEST(ZeldovichPancake, AnalyticBeforeTheCausticShockAfter) {
  const Pancake r = run_pancake(classic_hydro(), "zeldovich_pancake");
  // Measured (16^3 per type, one thread): max |x - x_ana| / L = 2.238e-3,
  // gas rms velocity error 3.436e-2. With G 4 % too large in the run's
  // forces 5.985e-3 and 5.297e-2, 4 % too small 4.838e-3 and 8.309e-2: the
  // bounds 3.5e-3 (margin 1.3e-3 either side) and 4.5e-2 (margin 1.1e-2
  // below, 0.8e-2 above) fail both.
  EXPECT_LT(r.max_dm, 3.5e-3);
  EXPECT_LT(r.rms_v, 0.045);
  expect_shocked_slab(r);
}

TEST(ZeldovichPancake, ModernSchemeAnalyticBeforeTheCausticShockAfter) {
  const Pancake r = run_pancake(modern_hydro(3), "zeldovich_pancake_modern");
  // Measured (16^3 per type, one thread): max |x - x_ana| / L = 2.238e-3
  // (the dark matter follows gravity: as the classic run's to 4 digits, so
  // its bound 3.5e-3 and its G +-4 % figures hold), gas rms velocity error
  // 1.309e-2 (bound 2.0e-2, margin 0.7e-2: the switch keeps alpha off in
  // the smooth flow before the caustic; with alpha = 0.8 Balsara 3.4e-2).
  // After the caustic T_max = 3.81e7 K, 3072 particles above 1e6 K, mean x
  // 1.4e-9 L, mean |x| 0.032 L; the far gas at one temperature, 2.3e3 K
  // (classic 0.15 K), with alpha_u = 0.12 and alpha 5e-59 there: heat
  // conducted from the slab across h = 0.23 L (200 neighbours in a 16^3
  // box), within the common bound 1e4 K. 106 s on one core at load 9.
  EXPECT_LT(r.max_dm, 3.5e-3);
  EXPECT_LT(r.rms_v, 0.020);
  expect_shocked_slab(r);
}

}  // namespace
}  // namespace virial::validation
