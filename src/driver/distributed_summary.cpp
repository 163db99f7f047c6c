//! The per-process run summary of driver/distributed_summary.hpp.
#include "driver/distributed_summary.hpp"

#include <cstdio>

namespace virial::driver {

std::vector<std::string> distributed_summary(const parallel::Communicator& comm,
                                             const integrate::PhaseTimes& phases,
                                             const integrate::DistributedTimes& parts,
                                             std::size_t n_local, double wall) {
  struct Row {
    double n, phases, decompose, halo, let, reduce, exchange, bytes, messages, ghosts, updates,
        nodes, particles, halo_bytes, halo_messages, let_bytes, let_messages, decompositions,
        rebalances, calls;
  };
  const parallel::Traffic& tr = comm.traffic();
  const Row mine{static_cast<double>(n_local),
                 phases.total() - phases.io,
                 parts.decompose,
                 parts.halo,
                 parts.let,
                 tr.reduce_seconds,
                 tr.exchange_seconds,
                 static_cast<double>(tr.bytes_sent),
                 static_cast<double>(tr.messages_sent),
                 static_cast<double>(parts.ghosts),
                 static_cast<double>(parts.ghost_updates),
                 static_cast<double>(parts.imported_nodes),
                 static_cast<double>(parts.imported_particles),
                 static_cast<double>(parts.halo_sent.bytes),
                 static_cast<double>(parts.halo_sent.messages),
                 static_cast<double>(parts.let_sent.bytes),
                 static_cast<double>(parts.let_sent.messages),
                 static_cast<double>(parts.decompositions),
                 static_cast<double>(parts.rebalances),
                 static_cast<double>(tr.calls)};
  const std::vector<Row> rows = comm.allgather(mine);
  std::vector<std::string> out;
  if (!comm.is_root()) return out;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const Row& x = rows[r];
    const double comm_s = x.reduce + x.exchange;
    char line[768];
    std::snprintf(line, sizeof line,
                  "virial: process %zu: %.0f particles; phases %.2f s, of which decomposition "
                  "%.2f (%.0f times, %.0f for imbalance), SPH halos %.2f, locally essential tree "
                  "%.2f s (without its walk); in "
                  "communication calls %.2f s = %.0f %% of %.2f s (reductions %.2f, exchanges "
                  "%.2f s; waits included; %.0f calls); sent %.1f MB in %.0f messages (SPH halos "
                  "%.3f MB in %.0f, locally essential tree %.3f MB in %.0f); received %.4g "
                  "ghosts, %.4g ghost updates, %.4g LET nodes and %.4g LET particles",
                  r, x.n, x.phases, x.decompose, x.decompositions, x.rebalances, x.halo, x.let,
                  comm_s, wall > 0 ? 100 * comm_s / wall : 0.0, wall, x.reduce, x.exchange, x.calls,
                  x.bytes / 1e6, x.messages, x.halo_bytes / 1e6, x.halo_messages, x.let_bytes / 1e6,
                  x.let_messages, x.ghosts, x.updates, x.nodes, x.particles);
    out.emplace_back(line);
  }
  return out;
}

}  // namespace virial::driver
