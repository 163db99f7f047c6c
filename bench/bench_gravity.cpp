// Gravity benchmarks: tree build, refit and the tree walk on Plummer spheres
// (N = 1e4, 1e5, 1e6), and, with --accuracy-table N, the table of median and
// 99th-percentile relative acceleration errors against direct summation, and
// with --sampled-accuracy N the same against direct sums at a random sample
// of targets (for N where the whole direct sum is too dear), with the walk's
// interaction counts and CPU time per setting.
//   bench_gravity [--benchmark_filter=...]
//   bench_gravity --accuracy-table 100000 [--softening EPS]
//   bench_gravity --sampled-accuracy 1000000 [--targets 2000] [--softening EPS] [--leaf-size 16]
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "gravity/direct.hpp"
#include "gravity/tree_gravity.hpp"
#include "ics/plummer.hpp"
#include "tree/octree.hpp"

using namespace virial;

namespace {

constexpr double kBenchSoftening = 0.01;  // Plummer-equivalent eps, a = 1

void BM_TreeBuild(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const ParticleStore<3> s0 = ics::plummer(n, 1);
  for (auto _ : state) {
    state.PauseTiming();
    ParticleStore<3> s = s0;
    state.ResumeTiming();
    auto t = tree::build(s, Box<3>::open(), tree::TreeParams{});
    benchmark::DoNotOptimize(t.mass.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}

void BM_TreeRefit(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  ParticleStore<3> s = ics::plummer(n, 1);
  auto t = tree::build(s, Box<3>::open(), tree::TreeParams{});
  for (auto _ : state) {
    tree::refit(t, s);
    benchmark::DoNotOptimize(t.mass.data());
  }
}

// Args: N, theta x 100, quadrupole.
void BM_TreeWalk(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  ParticleStore<3> s = ics::plummer(n, 1);
  auto t = tree::build(s, Box<3>::open(), tree::TreeParams{});
  gravity::GravityParams p;
  p.softening = kBenchSoftening;
  p.theta = static_cast<double>(state.range(1)) / 100.0;
  p.quadrupole = state.range(2) != 0;
  gravity::GravityStats st;
  for (auto _ : state) {
    st = gravity::tree_gravity(s, t, p, gravity::GeometricOpening::from(p));
    benchmark::DoNotOptimize(s.acc_grav.data());
  }
  state.counters["pp_per_particle"] = static_cast<double>(st.particle_interactions) / n;
  state.counters["pn_per_particle"] = static_cast<double>(st.node_interactions) / n;
  state.counters["threads"] = omp_get_max_threads();
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}

// Relative (GADGET) opening, a_old from a first geometric walk. Args: N, alpha x 1e4.
void BM_TreeWalkRelative(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  ParticleStore<3> s = ics::plummer(n, 1);
  auto t = tree::build(s, Box<3>::open(), tree::TreeParams{});
  gravity::GravityParams p;
  p.softening = kBenchSoftening;
  p.relative_tolerance = static_cast<double>(state.range(1)) * 1e-4;
  gravity::tree_gravity(s, t, p, gravity::GeometricOpening::from(p));
  const auto a_old = s.acc_grav;
  gravity::GravityStats st;
  for (auto _ : state) {
    state.PauseTiming();
    s.acc_grav = a_old;
    state.ResumeTiming();
    st = gravity::tree_gravity(s, t, p, gravity::RelativeOpening::from(p));
  }
  state.counters["pp_per_particle"] = static_cast<double>(st.particle_interactions) / n;
  state.counters["pn_per_particle"] = static_cast<double>(st.node_interactions) / n;
}

// Real (wall) time and the CPU time of all threads: on a loaded machine,
// CPU / threads estimates the unloaded wall time.
BENCHMARK(BM_TreeBuild)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TreeRefit)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TreeWalk)
    ->Args({10000, 50, 1})
    ->Args({100000, 50, 1})
    ->Args({1000000, 50, 1})
    ->Args({1000000, 70, 1})
    ->Args({1000000, 50, 0})
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TreeWalkRelative)
    ->Args({100000, 25})
    ->Args({1000000, 25})
    ->Args({1000000, 50})
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

struct Err {
  double median, p99;
};

Err errors(const std::vector<Vec<3>>& a, const std::vector<Vec<3>>& ref) {
  std::vector<double> e(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) e[i] = (a[i] - ref[i]).norm() / ref[i].norm();
  std::sort(e.begin(), e.end());
  return {e[e.size() / 2], e[static_cast<std::size_t>(0.99 * e.size())]};
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

//! Accuracy table: Plummer sphere of n particles (seed 1), direct reference.
int accuracy_table(std::size_t n, double eps) {
  ParticleStore<3> s = ics::plummer(n, 1);
  auto t0 = std::chrono::steady_clock::now();
  auto tree = tree::build(s, Box<3>::open(), tree::TreeParams{});
  std::printf("# Plummer N = %zu, softening eps = %g, leaf_size 16, threads %d; build %.3f s\n", n,
              eps, omp_get_max_threads(), seconds_since(t0));
  gravity::GravityParams p;
  p.softening = eps;
  ParticleStore<3> d = s;
  t0 = std::chrono::steady_clock::now();
  gravity::direct_gravity(d, p);
  std::printf("# direct summation %.2f s, E_pot %.10f\n", seconds_since(t0),
              gravity::potential_energy(d));
  std::printf("%-6s %-5s %-10s %-10s %-10s %-9s %-9s %-8s\n", "theta", "order", "median", "p99",
              "dE_pot/E", "pp/part", "pn/part", "walk_s");
  for (bool quad : {false, true}) {
    for (double theta : {0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 1.0}) {
      p.theta = theta;
      p.quadrupole = quad;
      t0 = std::chrono::steady_clock::now();
      const auto st = gravity::tree_gravity(s, tree, p, gravity::GeometricOpening::from(p));
      const double dt = seconds_since(t0);
      const Err e = errors(s.acc_grav, d.acc_grav);
      const double de = gravity::potential_energy(s) / gravity::potential_energy(d) - 1.0;
      std::printf("%-6.1f %-5s %-10.3e %-10.3e %-10.2e %-9.1f %-9.1f %-8.3f\n", theta,
                  quad ? "quad" : "mono", e.median, e.p99, de,
                  static_cast<double>(st.particle_interactions) / n,
                  static_cast<double>(st.node_interactions) / n, dt);
    }
  }
  p.theta = 0.5;
  p.quadrupole = true;
  for (double alpha : {0.001, 0.0025, 0.005, 0.01, 0.02}) {
    p.relative_tolerance = alpha;
    s.acc_grav = d.acc_grav;  // a_old = the exact previous-step acceleration
    t0 = std::chrono::steady_clock::now();
    const auto st = gravity::tree_gravity(s, tree, p, gravity::RelativeOpening::from(p));
    const double dt = seconds_since(t0);
    const Err e = errors(s.acc_grav, d.acc_grav);
    const double de = gravity::potential_energy(s) / gravity::potential_energy(d) - 1.0;
    std::printf("rel a=%-6g quad  %-10.3e %-10.3e %-10.2e %-9.1f %-9.1f %-8.3f\n", alpha, e.median,
                e.p99, de, static_cast<double>(st.particle_interactions) / n,
                static_cast<double>(st.node_interactions) / n, dt);
  }
  return 0;
}

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

//! Sampled accuracy: Plummer sphere of n particles (seed 1); the errors of
//! `nt` random distinct targets (seed 7) against their direct sums; per
//! setting the interactions per particle and the walk's wall and CPU time.
//! The relative criterion takes a_old from the theta 0.5 walk (as a run's
//! previous step would give it).
int sampled_accuracy(std::size_t n, double eps, std::size_t nt, int leaf_size) {
  ParticleStore<3> s = ics::plummer(n, 1);
  auto tree = tree::build(s, Box<3>::open(), tree::TreeParams{leaf_size, 0});
  nt = std::min(nt, n);
  std::vector<std::size_t> all(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = i;
  std::mt19937_64 rng(7);
  std::vector<std::size_t> targets;
  std::sample(all.begin(), all.end(), std::back_inserter(targets), nt, rng);
  gravity::GravityParams p;
  p.softening = eps;
  auto t0 = std::chrono::steady_clock::now();
  const std::vector<Vec<3>> ref = gravity::direct_gravity_at(s, p, targets);
  std::printf(
      "# Plummer N = %zu, eps = %g, leaf_size %d, threads %d, %zu sampled targets "
      "(direct %.2f s)\n",
      n, eps, leaf_size, omp_get_max_threads(), nt, seconds_since(t0));
  std::printf("%-16s %-10s %-10s %-9s %-9s %-8s %-8s\n", "setting", "median", "p99", "pp/part",
              "pn/part", "walk_s", "cpu_s");
  auto row = [&](const char* name, auto&& opening) {
    t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    const auto st = gravity::tree_gravity(s, tree, p, opening);
    const double cpu = cpu_seconds() - c0, dt = seconds_since(t0);
    std::vector<Vec<3>> a(nt);
    for (std::size_t k = 0; k < nt; ++k) a[k] = s.acc_grav[targets[k]];
    const Err e = errors(a, ref);
    std::printf("%-16s %-10.3e %-10.3e %-9.1f %-9.1f %-8.3f %-8.3f\n", name, e.median, e.p99,
                static_cast<double>(st.particle_interactions) / n,
                static_cast<double>(st.node_interactions) / n, dt, cpu);
  };
  char name[32];
  for (double theta : {0.4, 0.5, 0.55, 0.6}) {
    p.theta = theta;
    std::snprintf(name, sizeof name, "theta %g", theta);
    row(name, gravity::GeometricOpening::from(p));
  }
  p.theta = 0.5;
  gravity::tree_gravity(s, tree, p, gravity::GeometricOpening::from(p));
  const std::vector<Vec<3>> a_old = s.acc_grav;
  for (bool quad : {true, false}) {
    p.quadrupole = quad;
    for (double alpha : {0.001, 0.0025, 0.004, 0.005, 0.006, 0.0075, 0.01}) {
      if (!quad && alpha > 0.0025) break;
      p.relative_tolerance = alpha;
      s.acc_grav = a_old;
      std::snprintf(name, sizeof name, "alpha %g%s", alpha, quad ? "" : " mono");
      row(name, gravity::RelativeOpening::from(p));
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  auto option = [&](const char* key, double fallback) {
    for (int j = 1; j + 1 < argc; ++j)
      if (std::strcmp(argv[j], key) == 0) return std::stod(argv[j + 1]);
    return fallback;
  };
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--accuracy-table") == 0 && k + 1 < argc)
      return accuracy_table(static_cast<std::size_t>(std::stod(argv[k + 1])),
                            option("--softening", 0.0));
    if (std::strcmp(argv[k], "--sampled-accuracy") == 0 && k + 1 < argc)
      return sampled_accuracy(static_cast<std::size_t>(std::stod(argv[k + 1])),
                              option("--softening", 0.0),
                              static_cast<std::size_t>(option("--targets", 2000)),
                              static_cast<int>(option("--leaf-size", 16)));
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
