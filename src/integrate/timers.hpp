#pragma once
//! Wall-clock time spent per phase of a step, for the progress line and the
//! benchmark's time split (tree, density, hydro force, gravity, I/O).
#include <omp.h>

#include <cstdint>

namespace virial::integrate {

struct PhaseTimes {
  double tree = 0, density = 0, hydro = 0, gravity = 0, integrate = 0, io = 0;
  //! Sum of all phases [s].
  double total() const { return tree + density + hydro + gravity + integrate + io; }
};

//! Exchange payload sent to other processes by one part of the step.
struct SentTraffic {
  std::uint64_t bytes = 0;     //!< alltoallv payload [B]
  std::uint64_t messages = 0;  //!< non-empty alltoallv messages
};

//! Several processes: the work one process does not do, each part also
//! counted in the phase named (the communication calls' own times are
//! parallel::Communicator::traffic()).
struct DistributedTimes {
  double decompose = 0;  //!< decomposition and redistribution (in tree) [s]
  //! SPH ghosts: routes, copies, the work store of locals + ghosts and its
  //! tree, the ghosts' update, the locals back (in density and hydro) [s]
  double halo = 0;
  //! The locally essential tree: summaries, export, assembly, without the
  //! walk (in gravity) [s]
  double let = 0;
  std::uint64_t decompositions = 0;  //!< decompositions (with the tree rebuilds, and rebalances)
  std::uint64_t rebalances = 0;      //!< of which between rebuilds, for imbalance
  std::uint64_t ghosts = 0;          //!< ghosts received, summed over the halos
  std::uint64_t ghost_updates = 0;   //!< ghost updates received between the SPH passes
  std::uint64_t imported_nodes = 0;  //!< LET nodes received, summed over the passes
  std::uint64_t imported_particles = 0;  //!< LET particles received, summed over the passes
  SentTraffic halo_sent;  //!< sent by the SPH halos (ghosts, updates, marks, wake-ups)
  SentTraffic let_sent;   //!< sent by the locally essential tree (requests, summaries, imports)
};

//! Adds the exchange payload sent in its scope (Traffic: the bytes_sent and
//! messages_sent counters of parallel::Communicator::traffic()) to a
//! SentTraffic.
template <class Traffic>
class ScopedSent {
 public:
  ScopedSent(const Traffic& traffic, SentTraffic& sink)
      : traffic_(traffic),
        sink_(sink),
        bytes_(traffic.bytes_sent),
        messages_(traffic.messages_sent) {}
  ~ScopedSent() {
    sink_.bytes += traffic_.bytes_sent - bytes_;
    sink_.messages += traffic_.messages_sent - messages_;
  }
  ScopedSent(const ScopedSent&) = delete;
  ScopedSent& operator=(const ScopedSent&) = delete;

 private:
  const Traffic& traffic_;
  SentTraffic& sink_;
  std::uint64_t bytes_, messages_;
};

//! Adds the wall time of its scope to one PhaseTimes member.
class ScopedTimer {
 public:
  explicit ScopedTimer(double& sink) : sink_(sink), start_(omp_get_wtime()) {}
  ~ScopedTimer() { sink_ += omp_get_wtime() - start_; }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double& sink_;
  double start_;
};

}  // namespace virial::integrate
