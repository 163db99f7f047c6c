//! The one-process implementation of parallel::Communicator and Session, for
//! builds without MPI: reductions are the identity, exchanges are copies.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "parallel/communicator.hpp"

namespace virial::parallel {

void Communicator::barrier() const {}

void Communicator::allreduce(std::span<double>, Op) const {}
void Communicator::allreduce(std::span<std::uint64_t>, Op) const {}
void Communicator::allreduce(std::span<std::int64_t>, Op) const {}

void Communicator::allgather_bytes(const void* send, std::size_t bytes, void* recv) const {
  if (bytes > 0) std::memmove(recv, send, bytes);
}

void Communicator::broadcast_bytes(void*, std::size_t, int root) const {
  if (root != 0) throw std::invalid_argument("Communicator::broadcast_bytes: root must be 0");
}

std::vector<std::byte> Communicator::alltoallv_bytes(std::span<const std::byte> send,
                                                     std::span<const std::size_t> send_counts,
                                                     std::vector<std::size_t>& recv_counts) const {
  if (send_counts.size() != 1 || send_counts[0] != send.size())
    throw std::invalid_argument("Communicator::alltoallv_bytes: counts do not match the buffer");
  recv_counts.assign(1, send.size());
  return {send.begin(), send.end()};
}

void Communicator::abort(int status) const {
  std::exit(status);
}

Session::Session(int&, char**&, Start) {
  // Started by a launcher as one of several processes, but without MPI:
  // each process would run the whole job alone, writing the same files.
  const char* n = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (!n) n = std::getenv("PMI_SIZE");
  if (n && std::atoi(n) > 1) {
    std::fprintf(stderr,
                 "virial: error: started as one of %s processes, but this build has no MPI "
                 "(configure with -DVIRIAL_MPI=ON and Open MPI installed)\n",
                 n);
    std::_Exit(2);
  }
}
Session::~Session() = default;

bool Session::distributed_build() {
  return false;
}

bool Session::all_failing(double) const {
  return true;
}

}  // namespace virial::parallel
