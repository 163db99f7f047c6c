//! The MPI implementation of parallel::Communicator and Session (linked when
//! CMake finds MPI; backend/communicator_serial.cpp otherwise).
#include <mpi.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "parallel/communicator.hpp"

namespace virial::parallel {

namespace {

static_assert(sizeof(MPI_Comm) <= sizeof(std::uintptr_t));

MPI_Comm native(std::uintptr_t h) {
  MPI_Comm c;
  std::memcpy(&c, &h, sizeof c);
  return c;
}

std::uintptr_t opaque(MPI_Comm c) {
  std::uintptr_t h = 0;
  std::memcpy(&h, &c, sizeof c);
  return h;
}

void check(int rc, const char* what) {
  if (rc == MPI_SUCCESS) return;
  char msg[MPI_MAX_ERROR_STRING] = {};
  int len = 0;
  MPI_Error_string(rc, msg, &len);
  throw std::runtime_error(std::string("MPI ") + what + " failed: " + msg);
}

MPI_Op native(Op op) {
  switch (op) {
    case Op::Sum:
      return MPI_SUM;
    case Op::Min:
      return MPI_MIN;
    case Op::Max:
      return MPI_MAX;
  }
  return MPI_SUM;
}

template <class T>
void reduce(std::uintptr_t h, std::span<T> v, Op op, MPI_Datatype type) {
  if (v.empty()) return;
  if (v.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::invalid_argument("Communicator::allreduce: more than 2^31 values");
  check(MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), type, native(op),
                      native(h)),
        "Allreduce");
}

//! Adds the wall time of its scope to a Traffic member and counts the call.
class Timed {
 public:
  Timed(Traffic& t, double Traffic::*sink) : t_(t), sink_(sink), start_(MPI_Wtime()) { ++t.calls; }
  ~Timed() { t_.*sink_ += MPI_Wtime() - start_; }
  Timed(const Timed&) = delete;
  Timed& operator=(const Timed&) = delete;

 private:
  Traffic& t_;
  double Traffic::*sink_;
  double start_;
};

// Messages are cut into pieces below MPI's int count limit.
constexpr std::size_t kChunk = std::size_t{1} << 30;

}  // namespace

// A Communicator with handle 0 is the one process of a Session that did not
// start MPI (Start::WhenLaunched without a launcher): the serial backend's
// behaviour.

void Communicator::barrier() const {
  if (handle_ == 0) return;
  const Timed t(*traffic_, &Traffic::reduce_seconds);
  check(MPI_Barrier(native(handle_)), "Barrier");
}

void Communicator::allreduce(std::span<double> v, Op op) const {
  if (handle_ == 0) return;
  const Timed t(*traffic_, &Traffic::reduce_seconds);
  reduce(handle_, v, op, MPI_DOUBLE);
}
void Communicator::allreduce(std::span<std::uint64_t> v, Op op) const {
  if (handle_ == 0) return;
  const Timed t(*traffic_, &Traffic::reduce_seconds);
  reduce(handle_, v, op, MPI_UINT64_T);
}
void Communicator::allreduce(std::span<std::int64_t> v, Op op) const {
  if (handle_ == 0) return;
  const Timed t(*traffic_, &Traffic::reduce_seconds);
  reduce(handle_, v, op, MPI_INT64_T);
}

void Communicator::allgather_bytes(const void* send, std::size_t bytes, void* recv) const {
  if (handle_ == 0) {
    if (bytes > 0) std::memcpy(recv, send, bytes);
    return;
  }
  if (bytes > kChunk) throw std::invalid_argument("Communicator::allgather_bytes: > 1 GiB each");
  const Timed t(*traffic_, &Traffic::reduce_seconds);
  check(MPI_Allgather(send, static_cast<int>(bytes), MPI_BYTE, recv, static_cast<int>(bytes),
                      MPI_BYTE, native(handle_)),
        "Allgather");
}

void Communicator::broadcast_bytes(void* data, std::size_t bytes, int root) const {
  if (handle_ == 0) return;
  const Timed t(*traffic_, &Traffic::reduce_seconds);
  auto* p = static_cast<char*>(data);
  for (std::size_t off = 0; off < bytes; off += kChunk) {
    const int n = static_cast<int>(std::min(kChunk, bytes - off));
    check(MPI_Bcast(p + off, n, MPI_BYTE, root, native(handle_)), "Bcast");
  }
}

std::vector<std::byte> Communicator::alltoallv_bytes(std::span<const std::byte> send,
                                                     std::span<const std::size_t> send_counts,
                                                     std::vector<std::size_t>& recv_counts) const {
  const auto P = static_cast<std::size_t>(size_);
  if (send_counts.size() != P)
    throw std::invalid_argument("Communicator::alltoallv_bytes: one count per process needed");
  std::vector<std::size_t> send_off(P + 1, 0);
  for (std::size_t r = 0; r < P; ++r) send_off[r + 1] = send_off[r] + send_counts[r];
  if (send_off[P] != send.size())
    throw std::invalid_argument("Communicator::alltoallv_bytes: counts do not sum to the buffer");
  static_assert(sizeof(std::size_t) == sizeof(std::uint64_t));
  if (handle_ == 0) {
    recv_counts.assign(send_counts.begin(), send_counts.end());
    return {send.begin(), send.end()};
  }
  const Timed t(*traffic_, &Traffic::exchange_seconds);
  for (std::size_t r = 0; r < P; ++r) {
    if (r == static_cast<std::size_t>(rank_) || send_counts[r] == 0) continue;
    traffic_->bytes_sent += send_counts[r];
    ++traffic_->messages_sent;
  }
  recv_counts.assign(P, 0);
  check(MPI_Alltoall(send_counts.data(), 1, MPI_UINT64_T, recv_counts.data(), 1, MPI_UINT64_T,
                     native(handle_)),
        "Alltoall");
  std::vector<std::size_t> recv_off(P + 1, 0);
  for (std::size_t r = 0; r < P; ++r) recv_off[r + 1] = recv_off[r] + recv_counts[r];
  std::vector<std::byte> recv(recv_off[P]);
  // Point-to-point in chunks: no int overflow for large messages, and only
  // the pairs that exchange data send anything (sparse halo patterns).
  std::vector<MPI_Request> req;
  const int tag = 7151;
  const MPI_Comm c = native(handle_);
  for (std::size_t r = 0; r < P; ++r)
    for (std::size_t off = 0; off < recv_counts[r]; off += kChunk) {
      req.emplace_back();
      const int n = static_cast<int>(std::min(kChunk, recv_counts[r] - off));
      check(MPI_Irecv(recv.data() + recv_off[r] + off, n, MPI_BYTE, static_cast<int>(r), tag, c,
                      &req.back()),
            "Irecv");
    }
  for (std::size_t r = 0; r < P; ++r)
    for (std::size_t off = 0; off < send_counts[r]; off += kChunk) {
      req.emplace_back();
      const int n = static_cast<int>(std::min(kChunk, send_counts[r] - off));
      // MPI-3 takes const buffers; the cast is for older headers.
      check(MPI_Isend(const_cast<std::byte*>(send.data()) + send_off[r] + off, n, MPI_BYTE,
                      static_cast<int>(r), tag, c, &req.back()),
            "Isend");
    }
  if (!req.empty())
    check(MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE), "Waitall");
  return recv;
}

void Communicator::abort(int status) const {
  if (handle_ == 0) std::_Exit(status);
  MPI_Abort(native(handle_), status);
  std::abort();
}

Session::Session(int& argc, char**& argv, Start start) {
  // Open MPI, MPICH/PMI and PMIx launchers set these in every process they start.
  const bool launched = std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") ||
                        std::getenv("PMIX_RANK") || std::getenv("PMI_RANK");
  if (start == Start::WhenLaunched && !launched) return;
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised) throw std::logic_error("parallel::Session: MPI is already initialised");
  int provided = 0;
  check(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "Init_thread");
  // Errors come back as return codes (turned into exceptions by check()).
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  world_ = Communicator(opaque(MPI_COMM_WORLD), rank, size);
  MPI_Comm failures = MPI_COMM_NULL;
  check(MPI_Comm_dup(MPI_COMM_WORLD, &failures), "Comm_dup");
  failures_ = opaque(failures);
  started_ = true;
}

Session::~Session() {
  if (!started_) return;
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (finalised) return;
  MPI_Comm failures = native(failures_);
  MPI_Comm_free(&failures);
  MPI_Finalize();
}

bool Session::all_failing(double seconds) const {
  if (!started_ || world_.size() == 1) return true;
  MPI_Request request = MPI_REQUEST_NULL;
  if (MPI_Ibarrier(native(failures_), &request) != MPI_SUCCESS) return false;
  const double t0 = MPI_Wtime();
  for (;;) {
    int done = 0;
    if (MPI_Test(&request, &done, MPI_STATUS_IGNORE) != MPI_SUCCESS) return false;
    if (done) return true;
    if (MPI_Wtime() - t0 > seconds) return false;
    usleep(1000);  // the others' arrival, not this loop, sets the pace
  }
}

bool Session::distributed_build() {
  return true;
}

}  // namespace virial::parallel
