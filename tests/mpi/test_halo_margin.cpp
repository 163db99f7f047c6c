//! The density pass on several processes sizes its halo of ghosts for h up
//! to (1 + margin) times the current, and widens the margin when some h grew
//! beyond it (integrate/distributed_sph.cpp). When the tries run out, every
//! process throws the same error (the growth is a reduction over all of
//! them), instead of going on with halos that may lack neighbours or leaving
//! the others waiting. Evrard, 2000 particles, whose ICs' h are cut to 0.3
//! of the converged: the first density pass grows them ~3x, beyond the first
//! margin (1.5).
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <string>

#include "core/errors.hpp"
#include "ics/evrard.hpp"
#include "integrate/simulation.hpp"
#include "mpi_test_util.hpp"

namespace virial::parallel::test {
namespace {

//! The first force computation of the cut-h sphere with `retries` wider
//! margins allowed; the error message ("" if none).
std::string first_forces(const Communicator& comm, int retries) {
  ics::EvrardOptions o;
  o.n = 2000;
  auto ic = ics::evrard(o);
  integrate::SimulationParams p;
  p.hydro.enabled = true;
  p.hydro.gamma = 5.0 / 3;
  p.hydro.n_ngb = 50;
  p.gravity.enabled = true;
  p.gravity.softening = 0.04;
  {  // the converged h, cut to 0.3 of it
    integrate::Simulation<3> one(p, ic.store, ic.box, 0.0);
    one.start();
    ic.store = one.store();
    for (double& h : ic.store.h) h *= 0.3;
  }
  integrate::Simulation<3> sim(p, share_of(ic.store, comm), ic.box, 0.0);
  sim.distribute(comm);
  sim.set_halo_attempts(retries);
  try {
    sim.start();
  } catch (const RuntimeFailure& e) {
    return e.what();
  }
  return "";
}

TEST(HaloMargin, ExhaustedMarginFailsOnEveryProcessAlike) {
  const Communicator& comm = world();
  if (comm.size() == 1) GTEST_SKIP() << "one process has no halo";
  // No retry: the first margin (1.5) is too small for the growth (~3.3).
  const std::string what = first_forces(comm, 0);
  EXPECT_NE(what.find("beyond the halo margin (1.5) after 1 try,"), std::string::npos) << what;
  EXPECT_NE(what.find("SmoothingLength"), std::string::npos) << what;
  // The same message on every process (its hash, reduced).
  const auto hash = static_cast<std::uint64_t>(std::hash<std::string>{}(what));
  EXPECT_EQ(comm.allreduce(hash, Op::Min), comm.allreduce(hash, Op::Max));
  if (comm.is_root()) std::printf("  %d processes: %s\n", comm.size(), what.c_str());
  // With the retries (8 by default) the second margin covers the growth.
  EXPECT_EQ(first_forces(comm, 8), "");
}

}  // namespace
}  // namespace virial::parallel::test
