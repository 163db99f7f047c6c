//! TreePM's mesh on the processes' slabs (FFTW-MPI, gravity/periodic/
//! pm_mesh_slabs.cpp) against the one-process mesh of all particles
//! (docs/notes/parallel.md "TreePM on slabs"). Each process computes the
//! one-process field of the whole set too and compares its own particles.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "gravity/periodic/pm_mesh.hpp"
#include "mpi_test_util.hpp"
#include "parallel/mesh_processes.hpp"

namespace virial::parallel::test {
namespace {

using gravity::MassAssignment;
using gravity::MeshGradient;
using gravity::PmOptions;
using gravity::PmSolver;

constexpr double kBox = 2.0;

struct Bodies {
  std::vector<Vec<3>> pos;
  std::vector<double> mass;
};

//! n bodies, the same on every process: a uniform part (some outside the
//! box, which the mesh wraps), a clump across the periodic face x = 0, and
//! bodies on and next to the planes' boundaries (x = 0, the last cell's end).
Bodies bodies(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  Bodies b;
  for (std::size_t i = 0; i < n; ++i) {
    Vec<3> x(U(rng) * 1.5 * kBox - 0.25 * kBox, U(rng) * kBox, U(rng) * kBox);
    if (i % 3 == 1) {  // clump around (0, 0.6, 1.2) L/2, r^-2-like
      const double r = 0.25 * std::pow(U(rng), 2.0);
      x = Vec<3>(r * (2 * U(rng) - 1), 0.6 + r * (2 * U(rng) - 1), 1.2 + r * (2 * U(rng) - 1));
    }
    if (i % 97 == 0) x[0] = 0.0;
    if (i % 101 == 0) x[0] = std::nextafter(kBox, 0.0);
    b.pos.push_back(x);
    b.mass.push_back(0.5 + U(rng));
  }
  return b;
}

struct Config {
  int grid;
  MassAssignment assignment;
  MeshGradient gradient;
  bool interlace;
  std::string name() const {
    return std::to_string(grid) + (assignment == MassAssignment::Cic ? " CIC" : " TSC") +
           (gradient == MeshGradient::FourPoint ? " 4-point" : " spectral") +
           (interlace ? " interlaced" : "");
  }
};

//! How the bodies are shared: round robin (every process's bodies span the
//! box), or all on process 0 (the others have none but own slabs).
enum class Share { Scattered, AllOnRoot };

struct Worst {
  double acc = 0, pot = 0;
};

//! The worst difference (relative to the largest |a| and |phi| of the
//! one-process field) over every process's bodies.
Worst compare(const Config& c, Share share, const Bodies& all) {
  const Communicator& comm = world();
  PmOptions o;
  o.grid = c.grid;
  o.assignment = c.assignment;
  o.gradient = c.gradient;
  o.interlace = c.interlace;
  std::vector<Vec<3>> acc1;
  std::vector<double> pot1;
  PmSolver one(kBox, o);
  one.long_range(all.pos, all.mass, 1.0, acc1, pot1);

  Bodies mine;
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < all.pos.size(); ++i) {
    const bool keep = share == Share::Scattered ? static_cast<int>(i % comm.size()) == comm.rank()
                                                : comm.rank() == 0;
    if (!keep) continue;
    idx.push_back(i);
    mine.pos.push_back(all.pos[i]);
    mine.mass.push_back(all.mass[i]);
  }
  PmSolver slabs(kBox, o, mesh_processes(comm));
  std::vector<Vec<3>> acc;
  std::vector<double> pot;
  slabs.long_range(mine.pos, mine.mass, 1.0, acc, pot);
  // The slabs cover the mesh once, in blocks of at most ceil(n / P) planes.
  EXPECT_LE(slabs.slab().planes(), (c.grid + comm.size() - 1) / comm.size());
  EXPECT_EQ(comm.allreduce(std::uint64_t(slabs.slab().planes()), Op::Sum),
            static_cast<std::uint64_t>(c.grid));

  double amax = 0, pmax = 0;
  for (std::size_t i = 0; i < acc1.size(); ++i) {
    amax = std::max(amax, acc1[i].norm());
    pmax = std::max(pmax, std::fabs(pot1[i]));
  }
  Worst w;
  EXPECT_EQ(acc.size(), idx.size());
  for (std::size_t k = 0; k < idx.size(); ++k) {
    w.acc = std::max(w.acc, (acc[k] - acc1[idx[k]]).norm() / amax);
    w.pot = std::max(w.pot, std::fabs(pot[k] - pot1[idx[k]]) / pmax);
  }
  w.acc = comm.allreduce(w.acc, Op::Max);
  w.pot = comm.allreduce(w.pot, Op::Max);
  return w;
}

// Measured, worst of the four meshes, relative to the largest |a| and
// |phi|: 2 processes acc 9.1e-16, pot 8.4e-16; 3 processes (slabs of 6, 6,
// 4 planes for 16^3 and 11, 11, 10 for 32^3) acc 1.2e-15, pot 8.6e-16 (the
// FFTs' and the sums' order); 1 process under mpirun (FFTW-MPI against the
// serial plans) 0. Tolerance 1e-12. Mutations (3 processes): a body sent
// only to the owner of one plane of its window fails with 0.9 in acc and 1
// in pot; slabs without the 4-point differences' ghost planes fail the
// 4-point meshes with 2.4 in acc.
TEST(PmSlabs, LongRangeMatchesOneMesh) {
  const Bodies all = bodies(3000, 41);
  const Config configs[] = {
      {16, MassAssignment::Cic, MeshGradient::FourPoint, false},
      {16, MassAssignment::Tsc, MeshGradient::Spectral, true},
      {32, MassAssignment::Tsc, MeshGradient::FourPoint, true},
      {32, MassAssignment::Cic, MeshGradient::Spectral, false},
  };
  for (const Config& c : configs)
    for (const Share share : {Share::Scattered, Share::AllOnRoot}) {
      const Worst w = compare(c, share, all);
      const std::string what =
          c.name() + (share == Share::Scattered ? ", scattered" : ", all on process 0");
      EXPECT_LT(w.acc, 1e-12) << what;
      EXPECT_LT(w.pot, 1e-12) << what;
      if (world().is_root() && share == Share::Scattered)
        std::printf("  %s: worst acc %.2g, pot %.2g\n", what.c_str(), w.acc, w.pot);
    }
}

// A second call reuses the plans and slabs (the TreePM solver calls it at
// every force computation) and a process may give no bodies at all.
TEST(PmSlabs, RepeatedCallsAndEmptyProcesses) {
  const Communicator& comm = world();
  const Bodies all = bodies(500, 7);
  PmOptions o;
  o.grid = 16;
  PmSolver one(kBox, o), slabs(kBox, o, mesh_processes(comm));
  std::vector<Vec<3>> acc1, acc;
  std::vector<double> pot1, pot;
  one.long_range(all.pos, all.mass, 1.0, acc1, pot1);
  const bool last = comm.rank() == comm.size() - 1;
  const Bodies none;
  for (int call = 0; call < 2; ++call) {
    const Bodies& mine = last ? all : none;  // the last process holds every body
    slabs.long_range(mine.pos, mine.mass, 1.0, acc, pot);
    ASSERT_EQ(acc.size(), mine.pos.size());
    double worst = 0, amax = 0;
    for (std::size_t i = 0; i < acc.size(); ++i) {
      worst = std::max(worst, (acc[i] - acc1[i]).norm());
      amax = std::max(amax, acc1[i].norm());
    }
    EXPECT_LE(worst, 1e-12 * std::max(amax, 1.0)) << "call " << call;
  }
}

// Not a test: the time of one PM step (both interlaced meshes, TSC, spectral
// gradient: the defaults) for the cluster example's size, 2 x 32^3 bodies on
// the 128^3 mesh that gravity.pm_grid = 0 picks for them. Run by hand with
// `mpirun -np P build/tests/test_mpi --gtest_also_run_disabled_tests
// --gtest_filter=PmSlabs.DISABLED_StepTime` (docs/benchmarks.md "TreePM
// mesh on slabs"). CPU time includes MPI's busy waiting.
TEST(PmSlabs, DISABLED_StepTime) {
  const Communicator& comm = world();
  const Bodies all = bodies(65536, 3);
  Bodies mine;
  for (std::size_t i = 0; i < all.pos.size(); ++i)
    if (static_cast<int>(i % comm.size()) == comm.rank()) {
      mine.pos.push_back(all.pos[i]);
      mine.mass.push_back(all.mass[i]);
    }
  PmOptions o;
  o.grid = 128;
  PmSolver slabs(kBox, o, mesh_processes(comm));
  std::vector<Vec<3>> acc;
  std::vector<double> pot;
  slabs.long_range(mine.pos, mine.mass, 1.0, acc, pot);  // plans and slabs
  constexpr int kCalls = 5;
  comm.barrier();
  const auto w0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  for (int k = 0; k < kCalls; ++k) slabs.long_range(mine.pos, mine.mass, 1.0, acc, pot);
  const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC / kCalls;
  comm.barrier();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count() / kCalls;
  const double cpu_sum = comm.allreduce(cpu, Op::Sum), cpu_max = comm.allreduce(cpu, Op::Max);
  const int planes = slabs.slab().planes();
  const int max_planes = static_cast<int>(comm.allreduce(std::uint64_t(planes), Op::Max));
  // Real mesh with 8 ghost planes, the r2c buffer and the saved spectrum.
  const double mb = ((max_planes + 8.0) * 128 * 128 + 4.0 * max_planes * 128 * 65) * 8 / 1e6;
  if (comm.is_root())
    std::printf(
        "  PM step, 65536 bodies, 128^3, %d process(es): wall %.3f s, CPU per process "
        "max %.3f s, sum %.3f s; largest slab %d planes, ~%.0f MB of mesh\n",
        comm.size(), wall, cpu_max, cpu_sum, max_planes, mb);
}

}  // namespace
}  // namespace virial::parallel::test
