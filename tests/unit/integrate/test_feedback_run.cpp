// Stellar feedback in a Simulation (integrate/feedback_hooks.cpp): a
// periodic lattice of gas at rest, n_H = 1 cm^-3 and 1e4 K, with star
// particles whose supernovae go off in the first step. Each heated
// particle gains exactly Delta T, only a star's 48 nearest gas are heated,
// the energy given is E_feedback to round-off and the expected energy
// within Poisson noise; a blast run keeps E_tot - E_feedback; the checks
// that refuse a run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/errors.hpp"
#include "cosmology/background.hpp"
#include "input_error.hpp"
#include "integrate/simulation.hpp"

namespace virial::integrate {
namespace {

constexpr double kGamma = 5.0 / 3.0;
constexpr double kMp = 1.67262192e-24, kKb = 1.380649e-16, kX = 0.76;
// pc, solar mass, km/s: time unit 0.978 Myr, energy unit 1e10 erg/g.
const UnitSystem kUnits{3.085678e18, 1.98841e33, 1e5};
const double kRhoUnit = kUnits.mass_in_g / std::pow(kUnits.length_in_cm, 3);
const double kEnergyUnit = 1e10;
constexpr int kSide = 16;
constexpr double kSpacing = 50;  // pc
const Box<3> kBox = Box<3>::cubic(kSide * kSpacing);
// Delta u of 10^7.5 K for fully ionised gas, mu = 4 / (3 + 5 X), written out.
const double kHeating = kKb * 3.16228e7 / ((kGamma - 1) * (4 / (3 + 5 * kX)) * kMp) / kEnergyUnit;

//! The gas lattice at n_H = 1 and 1e4 K (neutral), at rest, and `stars`
//! star particles of 5 gas masses each on a 3^3 grid (their 48 nearest gas
//! do not overlap), formed one delay minus 0.01 time units before t = 0.
ParticleStore<3> lattice_with_stars(int stars, double delay) {
  ParticleStore<3> s;
  const int n_gas = kSide * kSide * kSide;
  s.resize(n_gas + stars, FieldGroups{FieldGroup::Gas, FieldGroup::Stars});
  const double rho = kMp / kX / kRhoUnit;
  const double m = rho * kSpacing * kSpacing * kSpacing;
  const double u = kKb * 1e4 / ((kGamma - 1) * 1.22 * kMp) / kEnergyUnit;
  std::size_t i = 0;
  for (int a = 0; a < kSide; ++a)
    for (int b = 0; b < kSide; ++b)
      for (int c = 0; c < kSide; ++c, ++i) {
        s.pos[i] = Vec<3>((a + 0.5) * kSpacing, (b + 0.5) * kSpacing, (c + 0.5) * kSpacing);
        s.vel[i].setZero();
        s.mass[i] = m;
        s.id[i] = i + 1;
        s.type[i] = ParticleType::Gas;
        s.u[i] = u;
      }
  for (int k = 0; k < stars; ++k, ++i) {
    const double step = kSide * kSpacing / 3;
    // Off the lattice points, so that the 48 nearest are one set.
    s.pos[i] = Vec<3>((k % 3 + 0.37) * step, (k / 3 % 3 + 0.41) * step, (k / 9 + 0.43) * step);
    s.vel[i].setZero();
    s.mass[i] = 5 * m;
    s.id[i] = 100000 + k;
    s.type[i] = ParticleType::Star;
    s.u[i] = 0;
    s.formation_time[i] = -delay + 0.01;
    s.initial_mass[i] = 5 * m;
  }
  return s;
}

//! The IDs of the n gas particles of `s` nearest to x (brute force).
std::vector<std::uint64_t> nearest_gas(const ParticleStore<3>& s, const Box<3>& box,
                                       const Vec<3>& x, int n) {
  std::vector<std::pair<double, std::uint64_t>> d;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.type[i] == ParticleType::Gas) d.push_back({box.separation(x, s.pos[i]).norm(), s.id[i]});
  std::sort(d.begin(), d.end());
  std::vector<std::uint64_t> ids;
  for (int q = 0; q < n; ++q) ids.push_back(d[q].second);
  return ids;
}

SimulationParams feedback_params() {
  SimulationParams p;
  p.gravity.enabled = false;
  p.hydro.gamma = kGamma;
  p.units = kUnits;
  p.feedback.enabled = true;
  return p;
}

using test::input_error_of;

double delay_of() {
  return 30 * 3.15576e13 / kUnits.time_in_s();
}

TEST(FeedbackRun, EachSupernovaHeatsSomeOfItsNearestGasByDeltaT) {
  // 27 stars of 5 gas masses: each heats on average 5 x 1.3115 = 6.56 of
  // its 48 nearest gas particles (p = 0.137), 177 in all (sigma 12.4).
  // Measured after the first step (t = 0.75): 161 heated (-1.3 sigma;
  // bound 4 sigma; heating every neighbour: 1296), each by Delta u to
  // 1.1e-12 (bound 1e-9; mu of neutral gas: 2.07 times less), none beyond
  // its star's 48 nearest; sum m du = E_feedback to 1.2e-13 (bound 1e-12)
  // and E_tot - E_tot,0 = E_feedback to 3.5e-14 (bound 1e-6; the lattice at
  // rest has no other change).
  constexpr int kStars = 27;
  const ParticleStore<3> ic = lattice_with_stars(kStars, delay_of());
  Simulation<3> sim(feedback_params(), ic, kBox, 0.0);
  sim.start();
  const double E0 = sim.conserved().E_tot();
  std::unordered_map<std::uint64_t, double> u0;
  for (std::size_t i = 0; i < ic.size(); ++i) u0[ic.id[i]] = ic.u[i];
  const BinStep r = sim.step_bins(5.0);
  ASSERT_EQ(r.too_short, 0.0);
  const auto& s = sim.store();
  // The 48 nearest gas of each star, by brute force.
  std::vector<std::vector<std::uint64_t>> nearest(kStars);
  for (int k = 0; k < kStars; ++k)
    nearest[k] = nearest_gas(ic, kBox, ic.pos[ic.size() - kStars + k], 48);
  int heated = 0, outside = 0;
  double worst = 0, given = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.type[i] != ParticleType::Gas) continue;
    const double du = s.u[i] - u0.at(s.id[i]);
    if (du < 0.5 * kHeating) continue;
    ++heated;
    given += s.mass[i] * du;
    worst = std::max(worst, std::abs(du / kHeating - 1));
    bool near = false;
    for (const auto& list : nearest)
      near = near || std::find(list.begin(), list.end(), s.id[i]) != list.end();
    outside += !near;
  }
  const double expected = kStars * 5 * sim.feedback()->energy(1.0) / kHeating;
  const double sigma = std::sqrt(expected * (1 - expected / (48.0 * kStars)));
  const double dE = sim.conserved().E_tot() - E0;
  std::printf(
      "heated %d (expected %.1f +- %.1f), max |du / Delta u - 1| = %.1e, outside %d, "
      "sum m du / E_feedback - 1 = %.1e, dE_tot / E_feedback - 1 = %.1e\n",
      heated, expected, sigma, worst, outside, given / sim.feedback_energy() - 1,
      dE / sim.feedback_energy() - 1);
  EXPECT_NEAR(heated, expected, 4 * sigma);
  EXPECT_LT(worst, 1e-9);
  EXPECT_EQ(outside, 0);
  EXPECT_NEAR(given / sim.feedback_energy(), 1.0, 1e-12);
  EXPECT_NEAR(dE / sim.feedback_energy(), 1.0, 1e-6);
}

TEST(FeedbackRun, BlastsKeepTheTotalEnergyAndWakeTheHeatedGas) {
  // Two stars' supernovae in the lattice, followed for 3 time units (3 Myr)
  // in the time bins: the first goes off at the end of the first step (t =
  // 0.75), where every particle ends its step; the second, at the farthest
  // place in the box, at t = 1.62, where the gas around it is in mid-step.
  // A heated particle in mid-step has the rest of its step cut to within
  // C h / c of its new sound speed. Measured: 6 heated in mid-step, their
  // longest rest 0.057 of C h / c_new (bound 1; without the cut: 2.7).
  // |E_tot - E_tot,0 - E_feedback| / E_feedback at most 2.8e-2 (bound
  // 4e-2; without the cut 5.5e-2). The first blast alone costs 6e-3 of its
  // energy (2.6e-3 with the classic scheme, 2.3e-3 at courant = 0.1: the
  // first steps of gas 3000 times hotter than its neighbours); the second,
  // in mid-step, 5 % of its own: its neighbours' closing kicks give the new
  // pressure over half of steps that began before it (the leapfrog's
  // limit; docs/physics.md §29).
  ParticleStore<3> ic = lattice_with_stars(2, delay_of());
  ic.formation_time[ic.size() - 1] += 1.6;
  // The farthest place from the first star in the periodic box.
  ic.pos[ic.size() - 1] = ic.pos[ic.size() - 2] + Vec<3>::Constant(0.5 * kSide * kSpacing);
  SimulationParams p = feedback_params();
  Simulation<3> sim(p, ic, kBox, 0.0);
  sim.start();
  const double E0 = sim.conserved().E_tot();
  std::uint64_t steps = 0, mid_step = 0;
  double worst = 0, worst_rest = 0;
  int events = 0;
  while (sim.time() < 3.0) {
    std::unordered_map<std::uint64_t, double> u_before;
    for (std::size_t i = 0; i < sim.store().size(); ++i)
      u_before[sim.store().id[i]] = sim.store().u[i];
    const double fb_before = sim.feedback_energy();
    const BinStep r = sim.step_bins(3.0);
    ASSERT_EQ(r.too_short, 0.0);
    ++steps;
    const auto& s = sim.store();
    if (sim.feedback_energy() > fb_before && ++events == 2) {
      const TimeLineState tl = sim.timeline();
      for (std::size_t i = 0; i < s.size(); ++i) {
        if (s.type[i] != ParticleType::Gas || s.u[i] - u_before.at(s.id[i]) < 0.5 * kHeating ||
            s.ti_end[i] == tl.ti_now)
          continue;
        ++mid_step;
        const double c_new = std::sqrt(kGamma * (kGamma - 1) * s.u[i]);
        const double rest = tl.line.span(s.ti_end[i] - tl.ti_now);
        worst_rest = std::max(worst_rest, rest / (p.hydro.courant * s.h[i] / c_new));
      }
    }
    if (sim.feedback_energy() > 0) {
      const Conserved c = sim.conserved();
      worst = std::max(worst, std::abs(c.E_tot() - E0 - c.E_feedback) / c.E_feedback);
    }
  }
  std::printf(
      "%llu steps, %d events, %llu heated in mid-step, rest / (C h / c_new) <= %.3f, "
      "max |E_tot - E0 - E_feedback| / E_feedback = %.2e\n",
      static_cast<unsigned long long>(steps), events, static_cast<unsigned long long>(mid_step),
      worst_rest, worst);
  EXPECT_EQ(events, 2);
  EXPECT_GT(mid_step, 0u);
  EXPECT_LT(worst_rest, 1.0);
  EXPECT_LT(worst, 4e-2);
}

TEST(FeedbackRun, ComovingRunsTimeTheDelayInCosmicTimeAndHeatPhysically) {
  // The lattice in a comoving run (flat LCDM 0.3 / 0.7, h = 0.7, kpc/h,
  // 1e10 Msun/h, km/s) at physical n_H = 1 from a = 0.5 to 0.501 (16 Myr of
  // cosmic time) in the time bins, with two stars of 5 gas masses whose
  // formation times are scale factors: one 22 Myr of cosmic time before
  // a = 0.5 (its supernovae go off within the run), one 10 Myr before (at
  // 20 Myr, after it). Measured: fired at the first step end 0.43 Myr after
  // the delay; 5 heated, all among the first star's 48 nearest (the
  // second's: none), each (physical u) by Delta u of 10^7.5 K to 1.5e-6 and
  // sum m du = E_feedback to 7.9e-7 (bounds 1e-4: the baseline is the
  // coldest gas's u, which the time bins' expansion spreads by ~1 % of the
  // cold u = 1.5e-4 Delta u; neutral gas's mu: a factor 2); with the
  // formation time read as a cosmic time none is heated.
  const UnitSystem u{3.085678e21, 1.989e43, 1e5};
  const double h = 0.7, a0 = 0.5, a1 = 0.501;
  SimulationParams p = feedback_params();
  p.cosmology.enabled = true;
  p.cosmology.h = h;
  p.hubble0 = u.hubble_100();
  p.gravity.enabled = true;  // comoving runs need it; the lattice feels none
  p.gravity.G = u.gravitational_constant();
  p.gravity.softening = 0.01;
  p.gravity.periodic_method = "ewald";
  p.units = u;
  const cosmology::Background bg(p.cosmology, p.hubble0);
  const double myr = 3.15576e13 / (u.time_in_s() / h);  // code time per Myr
  auto a_at = [&](double t) {                           // bisection of the cosmic time
    double lo = 0.1, hi = 1.0;
    for (int k = 0; k < 200; ++k) (bg.cosmic_time(0.5 * (lo + hi)) < t ? lo : hi) = 0.5 * (lo + hi);
    return 0.5 * (lo + hi);
  };
  const double t0 = bg.cosmic_time(a0);
  ParticleStore<3> s = lattice_with_stars(2, 0.0);
  const std::size_t star = s.size() - 2;
  s.formation_time[star] = a_at(t0 - 22 * myr);
  s.formation_time[star + 1] = a_at(t0 - 10 * myr);
  // The lattice's 50 physical pc spacing at a0, in comoving kpc/h.
  const double spacing = 0.05 * h / a0;
  const double m_code_in_msun = u.mass_in_g / h / 1.98841e33;
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.pos[i] *= spacing / kSpacing;
    s.mass[i] /= m_code_in_msun;
    s.initial_mass[i] /= m_code_in_msun;
    s.u[i] *= kEnergyUnit / (u.velocity_in_cm_per_s * u.velocity_in_cm_per_s);
  }
  const Box<3> box = Box<3>::cubic(kSide * spacing);
  const double du = kHeating * kEnergyUnit / (u.velocity_in_cm_per_s * u.velocity_in_cm_per_s);
  const std::vector<std::uint64_t> near = nearest_gas(s, box, s.pos[star], 48);
  Simulation<3> sim(p, s, box, std::log(a0));
  sim.start();
  // To the step end where the first supernova goes off (the second's is
  // after the run's end).
  while (sim.feedback_energy() == 0 && !sim.step_bins(std::log(a1)).synchronised) {
  }
  const double t_fired = bg.cosmic_time(std::exp(sim.time()));
  const auto& st = sim.store();
  // The unheated gas has followed the expansion since a0 (u ~ a^-2): its u
  // now is the baseline.
  double u_cold = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < st.size(); ++i)
    if (st.type[i] == ParticleType::Gas) u_cold = std::min(u_cold, st.u[i]);
  int heated = 0, outside = 0;
  double worst = 0, given = 0;
  for (std::size_t i = 0; i < st.size(); ++i) {
    if (st.type[i] != ParticleType::Gas || st.u[i] - u_cold < 0.5 * du) continue;
    ++heated;
    given += st.mass[i] * (st.u[i] - u_cold);
    worst = std::max(worst, std::abs((st.u[i] - u_cold) / du - 1));
    outside += std::find(near.begin(), near.end(), st.id[i]) == near.end();
  }
  std::printf(
      "comoving: fired %.3f Myr after the delay; %d heated (%d beyond the first star's "
      "48 nearest), max |du / Delta u - 1| = %.1e, sum m du / E_feedback - 1 = %.1e\n",
      (t_fired - t0 - 8 * myr) / myr, heated, outside, worst, given / sim.feedback_energy() - 1);
  // The step end after the delay: within the run's steps (~0.5 Myr here).
  EXPECT_GE(t_fired, t0 + 8 * myr * (1 - 1e-9));
  EXPECT_LT(t_fired, t0 + 9 * myr);
  EXPECT_GT(heated, 0);
  EXPECT_EQ(outside, 0);
  EXPECT_LT(worst, 1e-4);
  EXPECT_NEAR(given / sim.feedback_energy(), 1.0, 1e-4);
}

TEST(FeedbackRun, RefusesWhatItCannotDo) {
  const ParticleStore<3> ic = lattice_with_stars(1, delay_of());
  SimulationParams p = feedback_params();
  p.units.reset();
  std::string m = input_error_of([&] { Simulation<3> sim(p, ic, kBox, 0.0); });
  EXPECT_NE(m.find("feedback.enabled"), std::string::npos) << m;
  EXPECT_NE(m.find("physical units"), std::string::npos) << m;
  p = feedback_params();
  p.time.limiter = false;
  m = input_error_of([&] { Simulation<3> sim(p, ic, kBox, 0.0); });
  EXPECT_NE(m.find("time.limiter"), std::string::npos) << m;
  p = feedback_params();
  p.cooling.enabled = true;
  p.cooling.uv_background = false;
  p.star_formation.enabled = true;  // springel-hernquist: its P_eff holds the energy
  m = input_error_of([&] { Simulation<3> sim(p, ic, kBox, 0.0); });
  EXPECT_NE(m.find("star_formation.model"), std::string::npos) << m;
  EXPECT_NE(m.find("schmidt"), std::string::npos) << m;
  p.star_formation.model = "schmidt";
  EXPECT_EQ(input_error_of([&] { Simulation<3> sim(p, ic, kBox, 0.0); }), "");
}

}  // namespace
}  // namespace virial::integrate
