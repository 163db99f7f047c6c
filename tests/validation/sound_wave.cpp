//! A smooth flow: a small-amplitude sound wave in a periodic 1D tube and in a
//! 3D periodic box (gamma = 5/3, rho = 1, c = 1). With no shocks, the entropy
//! of every particle must stay constant to 1e-5 (measured 1e-8 .. 1e-7), and after
//! one period L / c the wave must be back where it started (sound speed and
//! dispersion of the SPH scheme). At 32^3 the fitted Fourier mode of the
//! velocity measures the amplitude the scheme keeps and the phase it loses
//! (tests/validation/hydro_schemes.hpp's modern scheme checked, the classic
//! one logged).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

#include "hydro_schemes.hpp"
#include "integrate/simulation.hpp"

namespace virial::validation {
namespace {

constexpr double kGamma = 5.0 / 3.0;
constexpr double kAmplitude = 1e-3;  // delta rho / rho

//! Lattice of n^Dim particles in a unit periodic box, displaced along x by a
//! right-moving wave of one wavelength.
template <int Dim>
ParticleStore<Dim> sound_wave(int n_side) {
  std::size_t n = 1;
  for (int d = 0; d < Dim; ++d) n *= n_side;
  ParticleStore<Dim> s;
  s.resize(n, true);
  const double k = 2 * M_PI, c = 1.0, P0 = c * c / kGamma;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t rest = i;
    Vec<Dim> x;
    for (int d = 0; d < Dim; ++d) {
      x[d] = (static_cast<double>(rest % n_side) + 0.5) / n_side;
      rest /= n_side;
    }
    const double x0 = x[0];
    x[0] = x0 - kAmplitude / k * std::sin(k * x0);  // rho = 1 + A cos(k x0)
    s.pos[i] = x;
    s.vel[i] = Vec<Dim>::Zero();
    s.vel[i][0] = c * kAmplitude * std::cos(k * x0);
    s.mass[i] = 1.0 / static_cast<double>(n);
    s.id[i] = i + 1;
    s.type[i] = ParticleType::Gas;
    const double rho = 1 + kAmplitude * std::cos(k * x0);
    s.rho[i] = rho;
    s.u[i] = P0 * std::pow(rho, kGamma) / rho / (kGamma - 1);  // isentropic
    s.h[i] = 0;                                                // let the density solver find it
  }
  return s;
}

template <int Dim>
void check_wave(int n_side, double n_ngb, double max_velocity_error) {
  integrate::SimulationParams p;
  p.gravity.enabled = false;
  p.hydro = classic_hydro();  // the bounds below were measured with it
  p.hydro.gamma = kGamma;
  p.hydro.n_ngb = n_ngb;
  integrate::Simulation<Dim> sim(p, sound_wave<Dim>(n_side), Box<Dim>::cubic(1.0), 0.0);
  sim.start();
  std::vector<double> A0(sim.store().size()), v0(sim.store().size());
  std::vector<std::uint64_t> id0 = sim.store().id;
  for (std::size_t i = 0; i < A0.size(); ++i) {
    A0[i] = sim.store().entropy[i];
    v0[i] = sim.store().vel[i][0];
  }
  const double period = 1.0;  // L / c
  while (sim.time() < period) sim.step(std::min(sim.timestep(), period - sim.time()));
  // Match particles by ID (the tree reorders the store).
  std::vector<std::size_t> where(id0.size() + 1);
  for (std::size_t i = 0; i < id0.size(); ++i) where[sim.store().id[i]] = i;
  double max_dA = 0, max_dv = 0;
  for (std::size_t k = 0; k < id0.size(); ++k) {
    const std::size_t i = where[id0[k]];
    max_dA = std::max(max_dA, std::abs(sim.store().entropy[i] / A0[k] - 1));
    max_dv = std::max(max_dv, std::abs(sim.store().vel[i][0] - v0[k]));
  }
  std::printf("%dD sound wave, %d per side: max |dA/A| = %.2e, max |dv| / v_amp = %.3f\n", Dim,
              n_side, max_dA, max_dv / kAmplitude);
  // Measured 1.1e-8 (1D) and 1.1e-7 (3D): the viscosity hardly heats a smooth
  // wave. Bound 1e-5, a hundred times the 3D value, so that spurious heating
  // of smooth flow is caught; the heating itself (dA/dt zero, of the wrong
  // sign or wrong in size) is tested against Rankine-Hugoniot in
  // tests/unit/integrate/test_shock_jump.cpp, which this test cannot see.
  EXPECT_LT(max_dA, 1e-5);
  // After one period the wave is back: velocity error a fraction of the
  // amplitude (a sound speed wrong by a fraction f shifts the phase by
  // 2 pi f: 10 % gives ~0.6 of the amplitude, 2 % ~0.13). The 3D wave has
  // only 24 particles per wavelength and is damped by the viscosity (Balsara
  // cannot tell a compression wave from a shock).
  EXPECT_LT(max_dv, max_velocity_error * kAmplitude);
}

TEST(SoundWave, OneDimensionEntropyConstantAndSpeedRight) {
  check_wave<1>(200, 5, 0.06);
}

TEST(SoundWave, ThreeDimensionsEntropyConstantAndSpeedRight) {
  check_wave<3>(24, 50, 0.35);
}

//! The wave's Fourier mode in v_x, C = (2 / N) sum_i v_x,i exp(-i k x_i)
//! at the particles' positions: on a uniform lattice the least-squares fit
//! of a cos(k x) + b sin(k x) to v_x, with C = a - i b. A right-moving wave
//! A cos(k (x - c t)) has C = A exp(-i k c t).
std::complex<double> velocity_mode(const ParticleStore<3>& s) {
  const double k = 2 * M_PI;
  std::complex<double> c = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    c += s.vel[i][0] * std::exp(std::complex<double>(0, -k * s.pos[i][0]));
  return 2.0 * c / static_cast<double>(s.size());
}

//! The fitted mode after one period against the start, C(L / c) / C(0) =
//! a exp(i phi): a is the amplitude kept, -phi / (2 pi) the wave's speed
//! error c_SPH / c - 1 (a phase lag of that fraction of a period).
struct WaveAfterOnePeriod {
  double amplitude;
  double speed_error;
};

WaveAfterOnePeriod wave_after_one_period(const sph::HydroParams& hydro, int n_side) {
  integrate::SimulationParams p;
  p.gravity.enabled = false;
  p.hydro = hydro;
  p.hydro.gamma = kGamma;
  integrate::Simulation<3> sim(p, sound_wave<3>(n_side), Box<3>::cubic(1.0), 0.0);
  sim.start();
  const std::complex<double> c0 = velocity_mode(sim.store());
  const double period = 1.0;  // L / c
  while (sim.time() < period) sim.step(std::min(sim.timestep(), period - sim.time()));
  const std::complex<double> ratio = velocity_mode(sim.store()) / c0;
  return {std::abs(ratio), -std::arg(ratio) / (2 * M_PI)};
}

TEST(SoundWave, ThreeDimensions32CubedModernSchemeKeepsAmplitudeAndPhase) {
  // Goal: after one period at 32^3 the fitted mode keeps >= 0.95 of its
  // amplitude and its phase within 3 % of a period (the wave speed within
  // 3 % of c).
  const auto modern = wave_after_one_period(modern_hydro(3), 32);
  std::printf("3D sound wave 32^3, modern: amplitude %.4f, speed error %+.4f\n", modern.amplitude,
              modern.speed_error);
  // The classic scheme for comparison, not checked: measured amplitude
  // 0.929 (Balsara's switch leaves alpha = 0.8 on a compression wave) and
  // speed error -2.15 % (the cubic spline with 50 neighbours).
  const auto classic = wave_after_one_period(classic_hydro(), 32);
  std::printf("3D sound wave 32^3, classic: amplitude %.4f, speed error %+.4f\n", classic.amplitude,
              classic.speed_error);
  // Modern measured 1.0000 and +0.05 %. Bounds tighter than the goal, from
  // the measured plus a margin: amplitude >= 0.99 (0.01, room for a
  // viscosity switch's residual alpha in smooth flow) and |speed error| <
  // 1 % (twenty times the measured). The classic scheme fails both.
  EXPECT_GE(modern.amplitude, 0.99);
  EXPECT_LT(std::abs(modern.speed_error), 0.01);
}

}  // namespace
}  // namespace virial::validation
