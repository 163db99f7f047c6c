//! Stellar feedback on several processes (integrate/feedback_hooks.cpp): a
//! periodic lattice of gas at rest (n_H = 1 cm^-3, 1e4 K; pc, Msun, km/s)
//! with eight stars whose supernovae go off in the first step, their
//! nearest gas split over the processes. Every gas particle's energy after
//! the step and E_feedback match one process's: the same neighbours, the
//! same draws (~0.2 s of one core per process).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "integrate/simulation.hpp"
#include "mpi_test_util.hpp"

namespace virial::parallel::test {
namespace {

TEST(DistributedFeedback, HeatingMatchesOneProcess) {
  const Communicator& comm = world();
  constexpr int side = 12, stars = 8;
  constexpr double spacing = 50, kMp = 1.67262192e-24, kKb = 1.380649e-16;
  const UnitSystem units{3.085678e18, 1.98841e33, 1e5};
  const double m = kMp / 0.76 / (units.mass_in_g / std::pow(units.length_in_cm, 3)) * spacing *
                   spacing * spacing;
  ParticleStore<3> ic = zeroed_store<3>(side * side * side + stars, true);
  const double delay = 30 * 3.15576e13 / units.time_in_s();
  for (std::size_t i = 0; i < ic.size(); ++i) {
    ic.id[i] = i + 1;
    if (i < side * side * side) {
      ic.pos[i] =
          (Vec<3>(i % side, i / side % side, i / (side * side)) + Vec<3>::Constant(0.5)) * spacing;
      ic.type[i] = ParticleType::Gas;
      ic.mass[i] = m;
      ic.u[i] = kKb * 1e4 / (2.0 / 3 * 1.22 * kMp) / 1e10;
      continue;
    }
    // Stars of 5 gas masses spread over the box, near the cuts between processes.
    const std::size_t k = i - side * side * side;
    ic.pos[i] =
        Vec<3>(0.3 + 0.5 * (k % 2), 0.27 + 0.5 * (k / 2 % 2), 0.49 + 0.02 * k) * (side * spacing);
    ic.type[i] = ParticleType::Star;
    ic.mass[i] = ic.initial_mass[i] = 5 * m;
    ic.formation_time[i] = -delay + 0.01;
  }
  const Box<3> box = Box<3>::cubic(side * spacing);
  integrate::SimulationParams p;
  p.gravity.enabled = false;
  p.hydro.gamma = 5.0 / 3;
  p.units = units;
  p.feedback.enabled = true;
  integrate::Simulation<3> ref(p, ic, box, 0.0);
  ref.start();
  ref.step_bins(3.0);
  integrate::Simulation<3> sim(p, share_of(ic, comm), box, 0.0);
  sim.distribute(comm);
  sim.start();
  sim.step_bins(3.0);
  std::unordered_map<std::uint64_t, double> u_ref;
  for (std::size_t i = 0; i < ref.store().size(); ++i) u_ref[ref.store().id[i]] = ref.store().u[i];
  double worst = 0;
  const ParticleStore<3>& s = sim.store();
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.type[i] == ParticleType::Gas)
      worst = std::max(worst, std::fabs(s.u[i] / u_ref.at(s.id[i]) - 1));
  worst = comm.allreduce(worst, Op::Max);
  const double e = sim.feedback_energy() / ref.feedback_energy() - 1;
  if (comm.is_root())
    std::printf("  feedback, %d processes: E_feedback / one process's - 1 = %.1e, worst u %.1e\n",
                comm.size(), e, worst);
  // Measured: E_feedback 0 / 4.4e-16 / 2.2e-16 off on 1 / 2 / 3 processes (bound
  // 1e-12), u 0 / 6.7e-16 / 3.3e-9 (bound 1e-6: on 3 processes the h
  // iteration stops elsewhere within hydro.h_tolerance, as in
  // DistributedMissingH). A neighbour missed or heated twice changes its u
  // by a factor ~5000 (Delta T / T) and E_feedback by ~1/50.
  EXPECT_GT(ref.feedback_energy(), 0.0);
  EXPECT_LT(std::fabs(e), 1e-12);
  EXPECT_LT(worst, 1e-6);
}

}  // namespace
}  // namespace virial::parallel::test
