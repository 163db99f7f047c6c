//! Ideal MHD on several processes against one (docs/notes/parallel.md "SPH
//! passes"): the ghosts carry B and psi / c_h in a message of their own, the
//! owners take back dB/dt, d(psi / c_h)/dt and div B (and in 1D / 2D the
//! acceleration out of the plane). The circularly polarised Alfven wave
//! (ics/alfven_wave.hpp) in the time bins; every process also runs the
//! one-process reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "ics/alfven_wave.hpp"
#include "integrate/simulation.hpp"
#include "mpi_test_util.hpp"

namespace virial::parallel::test {
namespace {

//! The wave in Dim dimensions (1D / 2D: its components out of the plane are
//! vel_out and B's, which the ghosts carry too).
template <int Dim>
void alfven_wave_matches_one_process() {
  const Communicator& comm = world();
  ics::AlfvenWaveOptions o;
  o.n = 16;  // 16 spacings per wavelength
  for (int d = 1; d < Dim; ++d) o.n *= 8;
  const auto ic = ics::alfven_wave<Dim>(o);
  integrate::SimulationParams p;
  p.gravity.enabled = false;
  p.hydro.gamma = ic.gamma;
  p.time.block_steps = true;
  p.mhd.enabled = true;
  integrate::Simulation<Dim> ref(p, ic.store, ic.box, 0.0);
  ref.start();
  integrate::Simulation<Dim> sim(p, share_of(ic.store, comm), ic.box, 0.0);
  sim.distribute(comm);
  sim.start();
  double worst_b = 0, worst_psi = 0, worst_v_out = 0, b_max = 0;
  WorstDiff worst;
  for (int step = 0; step < 10; ++step) {
    const double target = 0.05 * (step + 1);
    while (ref.time() < target) ref.step_bins(target);
    while (sim.time() < target) sim.step_bins(target);
    std::unordered_map<std::uint64_t, std::size_t> at;
    const auto& r = ref.store();
    for (std::size_t i = 0; i < r.size(); ++i) at[r.id[i]] = i;
    const auto& s = sim.store();
    for (std::size_t i = 0; i < s.size(); ++i) {
      const std::size_t j = at.at(s.id[i]);
      worst_b = std::max(worst_b, (s.b_field[i] - r.b_field[j]).norm());
      worst_psi = std::max(worst_psi, std::abs(s.psi[i] - r.psi[j]));
      if constexpr (Dim < 3)
        worst_v_out = std::max(worst_v_out, (s.vel_out[i] - r.vel_out[j]).norm());
      b_max = std::max(b_max, r.b_field[j].norm());
    }
    worst.take(compare_by_id(sim.store(), ref.store(), 1.0));
  }
  worst_b = comm.allreduce(worst_b, Op::Max);
  worst_psi = comm.allreduce(worst_psi, Op::Max);
  worst_v_out = comm.allreduce(worst_v_out, Op::Max);
  const double e_ref = ref.conserved().E_mag, e_sim = sim.conserved().E_mag;
  if (comm.is_root())
    std::printf(
        "  mhd %dD, %d processes: worst |dB| %.2e (|B| up to %.3f), |d psi| %.2e, pos %.2e, "
        "vel %.2e, vel out of the plane %.2e; E_mag %.17g vs %.17g\n",
        Dim, comm.size(), worst_b, b_max, worst_psi, worst.pos, worst.vel, worst_v_out, e_sim,
        e_ref);
  // Measured 0 on 1, 2 and 3 processes (the one-process arithmetic). Mutation
  // (checked): the ghosts' field left at 0 gives |dB| = 0.66 on 2 processes.
  EXPECT_EQ(worst_b, 0.0);
  EXPECT_EQ(worst_psi, 0.0);
  EXPECT_EQ(worst.pos, 0.0);
  EXPECT_EQ(worst.vel, 0.0);
  EXPECT_EQ(worst_v_out, 0.0);
  EXPECT_NEAR(e_sim, e_ref, 1e-12 * e_ref);  // summed in another order
}

TEST(DistributedMhd, AlfvenWaveMatchesOneProcessBitForBit) {
  alfven_wave_matches_one_process<3>();
}

// 1.5D / 2.5D: measured 0 as in 3D on 2 and 3 processes; the ghosts'
// vel_out left at 0 (a mutation, checked) gives |dB| 0.196 (1D) and 0.191
// (2D) on 2 processes.
TEST(DistributedMhd, OneAndTwoDimensionsMatchOneProcessBitForBit) {
  alfven_wave_matches_one_process<1>();
  alfven_wave_matches_one_process<2>();
}

}  // namespace
}  // namespace virial::parallel::test
