//! run_collectively: one process's error becomes every process's (parallel/collective.hpp).
#include "parallel/collective.hpp"

#include <exception>
#include <string>

#include "core/errors.hpp"

namespace virial::parallel {

void run_collectively(const Communicator& comm, const std::function<void()>& work) {
  int kind = 0;  // 0 ok, 1 runtime failure, 2 bad input
  std::string msg;
  std::exception_ptr error;
  try {
    work();
  } catch (const InputError& e) {
    kind = 2, msg = e.what(), error = std::current_exception();
  } catch (const std::exception& e) {
    kind = 1, msg = e.what(), error = std::current_exception();
  }
  const auto P = static_cast<std::uint64_t>(comm.size());
  if (P == 1) {  // one process: the error as it was
    if (error) std::rethrow_exception(error);
    return;
  }
  const std::uint64_t first =
      comm.allreduce(kind ? static_cast<std::uint64_t>(comm.rank()) : P, Op::Min);
  if (first == P) return;
  const int root = static_cast<int>(first);
  std::uint64_t head[2] = {static_cast<std::uint64_t>(kind), msg.size()};
  comm.broadcast_bytes(head, sizeof head, root);
  msg.resize(head[1]);
  comm.broadcast_bytes(msg.data(), msg.size(), root);
  msg = "process " + std::to_string(root) + ": " + msg;
  if (head[0] == 2) throw InputError(msg);
  throw RuntimeFailure(msg);
}

}  // namespace virial::parallel
