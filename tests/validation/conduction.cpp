//! Artificial conduction (Price 2008; docs/physics.md "Artificial conduction
//! (Price 2008)") in 1D, driven through the `virial` binary with the classic
//! scheme (classic_hydro) and the same scheme with hydro.conduction =
//! "price08": a contact discontinuity in pressure equilibrium moving through
//! a periodic box (the pressure blip of the classic scheme, and how far u
//! spreads), and the Sod tube against its exact solution (Toro 2009, ch. 4).
#include <algorithm>
#include <cmath>
#include <fstream>

#include "core/box.hpp"
#include "core/particle_store.hpp"
#include "hydro_schemes.hpp"
#include "io/snapshot.hpp"
#include "riemann_exact.hpp"
#include "run_util.hpp"

namespace virial::validation {
namespace {

constexpr double kGamma = 5.0 / 3.0;

//! A periodic unit box with rho = 4 in [1/4, 3/4) and rho = 1 outside, P = 1,
//! every particle moving at v = 1 (equal masses: 4 times as many particles per
//! length in the dense band), n particles in all.
ParticleStore<1> moving_contact(std::size_t n) {
  const std::size_t n_dense = 4 * n / 5, n_light = n - n_dense;
  const double m = 2.5 / static_cast<double>(n);  // total mass 0.5 x 4 + 0.5 x 1
  ParticleStore<1> s;
  s.resize(n, true);
  auto put = [&](std::size_t k, double x, double rho) {
    s.pos[k] = Vec<1>(x);
    s.vel[k] = Vec<1>(1.0);
    s.mass[k] = m;
    s.id[k] = k + 1;
    s.type[k] = ParticleType::Gas;
    s.rho[k] = rho;
    s.h[k] = 2.5 * m / rho;  // 5 neighbours: 2 h rho = 5 m
    s.u[k] = 1.0 / ((kGamma - 1) * rho);
  };
  for (std::size_t k = 0; k < n_dense; ++k) put(k, 0.25 + (k + 0.5) * 0.5 / n_dense, 4.0);
  for (std::size_t k = 0; k < n_light; ++k) {
    const double x = 0.75 + (k + 0.5) * 0.5 / n_light;
    put(n_dense + k, x < 1 ? x : x - 1, 1.0);
  }
  return s;
}

//! Runs the moving contact for two box crossings with `extra` --set options;
//! the particles at t = 2.
ParticleStore<1> run_contact(const std::string& name, const std::string& extra) {
  const std::string dir = fresh_dir("conduction_contact_" + name);
  io::SnapshotMeta meta;
  meta.gamma = kGamma;
  io::write_snapshot<1>(dir + "/ics.h5", moving_contact(500), Box<1>::cubic(1.0), meta);
  {
    std::ofstream toml(dir + "/params.toml");
    toml << "[ic]\nfile = \"" << dir << "/ics.h5\"\n[time]\nt_end = 2.0\n[output]\ninterval = 2.0\n"
         << "[gravity]\nenabled = false\n[hydro]\ngamma = " << kGamma << "\n";
  }
  const sph::HydroParams c = classic_hydro();
  EXPECT_EQ(virial("run " + dir + "/params.toml --out " + dir +
                   "/out --set hydro.kernel=" + c.kernel + " --set hydro.viscosity=" + c.viscosity +
                   " --set hydro.alpha=0.8 --set hydro.conduction=" + c.conduction + " " + extra),
            0);
  auto snap = io::read_particles<1>(dir + "/out/snapshot_0001.h5");
  EXPECT_NEAR(snap.meta.time, 2.0, 1e-12);
  return std::move(snap.store);
}

//! max |P - 1| over the particles.
double blip(const ParticleStore<1>& s) {
  double b = 0;
  for (const double p : s.pressure) b = std::max(b, std::abs(p - 1.0));
  return b;
}

// Classic SPH keeps the entropy step sharp: the smoothed density against the
// sharp A gives a pressure blip at the contact, with the spurious surface
// tension that holds back mixing (Agertz et al. 2007; Price 2008 sec. 2).
// Conduction spreads u at the contact and lowers it. The velocity signal
// speed acts only as fast as the blip stirs the particles: max |P - 1| =
// 0.511 at t = 0 (both), at t = 1, 2, 4: 0.494, 0.496, 0.495 classic,
// 0.350, 0.329, 0.298 with conduction; a conduction of the wrong sign
// raises it to 0.823 at t = 2.
TEST(Conduction, MovingContactLosesItsPressureBlip) {
  const ParticleStore<1> classic = run_contact("classic", "");
  const ParticleStore<1> conducting = run_contact("price08", "--set hydro.conduction=price08");
  const double b_classic = blip(classic), b_conducting = blip(conducting);
  std::printf("moving contact at t = 2: max |P - 1| = %.4f classic, %.4f with conduction\n",
              b_classic, b_conducting);
  // Measured ratio 0.66 at t = 2; bound 0.8.
  EXPECT_LT(b_conducting, 0.8 * b_classic);
}

struct L1 {
  double rho = 0, vel = 0, pressure = 0;
};

struct SodResult {
  L1 l1;
  double contact_blip = 0;  //!< max |P - P*| / P* within 0.05 of the contact
};

//! The 1D Sod tube at t = 0.2 (examples/sod/params.toml) with `extra`: the
//! volume-weighted L1 errors over the standard domain, and the blip.
SodResult run_sod(const std::string& name, const std::string& extra) {
  const std::string dir = fresh_dir("conduction_sod_" + name);
  EXPECT_EQ(virial("ic sod --dim 1 --n 450 -o " + dir + "/ics.h5"), 0);
  EXPECT_EQ(
      virial("run " + source_path("examples/sod/params.toml") + " --set ic.file=" + dir +
             "/ics.h5 --out " + dir + "/out " + hydro_set_options(classic_hydro()) + " " + extra),
      0);
  const auto snap = io::read_particles<1>(dir + "/out/snapshot_0002.h5");
  const auto& s = snap.store;
  const double t = snap.meta.time;
  const ExactRiemann exact({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4);
  L1 e;
  double volume = 0, blip = 0;
  const double p_star = exact.sample(0.0).p;
  const double x_contact = 0.5 + exact.sample(0.0).u * t;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = s.pos[i][0] - 0.5;
    if (x < 0 || x > 1) continue;
    if (std::abs(x - x_contact) < 0.05)
      blip = std::max(blip, std::abs(s.pressure[i] - p_star) / p_star);
    const GasState q = exact.sample((x - 0.5) / t);
    const double w = s.mass[i] / s.rho[i];
    e.rho += w * std::abs(s.rho[i] - q.rho);
    e.vel += w * std::abs(s.vel[i][0] - q.u);
    e.pressure += w * std::abs(s.pressure[i] - q.p);
    volume += w;
  }
  e.rho /= volume;
  e.vel /= volume;
  e.pressure /= volume;
  std::printf("sod 1D 450 (%s): L1 rho = %.4f, v = %.4f, P = %.4f; contact blip %.4f\n",
              name.c_str(), e.rho, e.vel, e.pressure, blip);
  return {e, blip};
}

// Sod with conduction stays within the bounds of validate_sod's 1D test
// (N = 450: 0.01 / 0.03 / 0.012; measured 0.0066 / 0.020 / 0.0077 without
// conduction, 0.0068 / 0.0202 / 0.0077 with it), and its pressure blip at
// the contact (max |P - P*| / P* within 0.05 of it) shrinks: measured 0.109
// classic, 0.082 with conduction (0.153 with the conduction's sign flipped);
// bound 0.9 of the classic.
TEST(Conduction, SodStaysWithinItsExactSolutionBounds) {
  const SodResult classic = run_sod("classic", "");
  const SodResult e = run_sod("price08", "--set hydro.conduction=price08");
  EXPECT_LT(e.l1.rho, 0.01);
  EXPECT_LT(e.l1.vel, 0.03);
  EXPECT_LT(e.l1.pressure, 0.012);
  EXPECT_LT(e.contact_blip, 0.9 * classic.contact_blip);
}

}  // namespace
}  // namespace virial::validation
