//! Tree benchmarks: build (keys, sort, permute, nodes, moments), refit, and
//! the neighbour search (uniform 3D, ~50 neighbours) at N = 1e4, 1e5, 1e6.
//! Run: build-*/bench/bench_tree --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/box.hpp"
#include "core/particle_store.hpp"
#include "tree/neighbours.hpp"
#include "tree/octree.hpp"

namespace {

using virial::Box;
using virial::ParticleStore;
using virial::ParticleType;
using virial::Vec;
namespace tree = virial::tree;

//! Uniform random particles in the unit cube; gas with h for ~n_ngb neighbours if with_gas.
ParticleStore<3> uniform_store(std::size_t n, bool with_gas, double n_ngb = 50.0) {
  ParticleStore<3> s;
  s.resize(n, with_gas);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double h = std::cbrt(3.0 * n_ngb / (4.0 * std::numbers::pi * static_cast<double>(n)));
  for (std::size_t i = 0; i < n; ++i) {
    s.pos[i] = Vec<3>(u(rng), u(rng), u(rng));
    s.vel[i].setZero();
    s.mass[i] = 1.0 / static_cast<double>(n);
    s.id[i] = i;
    s.type[i] = with_gas ? ParticleType::Gas : ParticleType::Collisionless;
    if (with_gas) s.h[i] = h;
  }
  return s;
}

void BM_TreeBuild(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto pristine = uniform_store(n, false);
  tree::Octree<3> t;
  ParticleStore<3> s;
  for (auto _ : state) {
    state.PauseTiming();
    s = pristine;  // unsorted input each time
    state.ResumeTiming();
    t = tree::build(s, Box<3>::open(), tree::TreeParams{});
    benchmark::DoNotOptimize(t.mass.data());
  }
  state.counters["nodes"] = static_cast<double>(t.size());
  state.counters["leaves"] = static_cast<double>(t.leaves.size());
  state.counters["tree_B_per_part"] = static_cast<double>(t.bytes()) / n;
  state.counters["store_B_per_part"] = static_cast<double>(s.bytes()) / n;
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}

void BM_TreeRefit(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  auto s = uniform_store(n, false);
  auto t = tree::build(s, Box<3>::open(), tree::TreeParams{});
  for (auto _ : state) {
    tree::refit(t, s);
    benchmark::DoNotOptimize(t.quad.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}

void BM_FindNeighbours(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  auto s = uniform_store(n, true);
  const auto box = Box<3>::cubic(1.0);
  auto t = tree::build(s, box, tree::TreeParams{});
  tree::NeighbourLists nl;
  for (auto _ : state) {
    nl = tree::find_neighbours(t, s, box, tree::NeighbourMode::Gather);
    benchmark::DoNotOptimize(nl.index.data());
  }
  state.counters["mean_ngb"] = static_cast<double>(nl.index.size()) / n;
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}

}  // namespace

BENCHMARK(BM_TreeBuild)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_TreeRefit)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_FindNeighbours)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
