#pragma once
//! The one interface to inter-process communication. Everything outside
//! src/parallel/backend calls this class only; CMake links exactly one
//! implementation: backend/communicator_mpi.cpp (Open MPI, when found) or
//! backend/communicator_serial.cpp (one process, plain copies). Collective
//! calls must be made by every process of the communicator in the same order.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <span>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace virial::parallel {

//! Reduction operations of allreduce.
enum class Op : std::uint8_t { Sum, Min, Max };

//! What the communication calls of one process cost (the benchmark's
//! communication share of a step: docs/benchmarks.md "Several processes").
//! Wall times include the wait for the other processes (load imbalance, and
//! Open MPI's spinning on an oversubscribed machine).
struct Traffic {
  double reduce_seconds = 0;        //!< in allreduce, allgather, broadcast, barrier
  double exchange_seconds = 0;      //!< in alltoallv (counts and data)
  std::uint64_t calls = 0;          //!< collective calls made
  std::uint64_t bytes_sent = 0;     //!< alltoallv payload sent to other processes
  std::uint64_t messages_sent = 0;  //!< alltoallv messages (non-empty, to other processes)
  double seconds() const { return reduce_seconds + exchange_seconds; }
};

//! A group of processes (MPI_COMM_WORLD or a duplicate of it). Cheap to copy;
//! copies refer to the same group and count into the same Traffic. Made by
//! Session::world().
class Communicator {
 public:
  //! This process's index in the group, 0 .. size() - 1.
  int rank() const { return rank_; }
  //! Number of processes in the group.
  int size() const { return size_; }
  //! True for rank 0 (the process that prints and writes single files).
  bool is_root() const { return rank_ == 0; }

  //! Waits until every process has called it.
  void barrier() const;

  //! Element-wise reduction over all processes, in place (every process gets the result).
  void allreduce(std::span<double> v, Op op) const;
  //! Element-wise reduction of unsigned 64-bit integers, in place.
  void allreduce(std::span<std::uint64_t> v, Op op) const;
  //! Element-wise reduction of signed 64-bit integers, in place.
  void allreduce(std::span<std::int64_t> v, Op op) const;

  //! Reduction of one value.
  template <class T>
  T allreduce(T x, Op op) const {
    allreduce(std::span<T>(&x, 1), op);
    return x;
  }

  //! Every process contributes `bytes` bytes from `send`; `recv` (size() *
  //! bytes) receives them in rank order.
  void allgather_bytes(const void* send, std::size_t bytes, void* recv) const;

  //! One value from every process, in rank order.
  template <class T>
  std::vector<T> allgather(const T& x) const {
    static_assert(std::is_trivially_copyable_v<T>);
    std::vector<T> out(static_cast<std::size_t>(size_));
    allgather_bytes(&x, sizeof(T), out.data());
    return out;
  }

  //! Copies `bytes` bytes at `data` from process `root` to every process.
  void broadcast_bytes(void* data, std::size_t bytes, int root) const;

  //! Sends send[offset_r .. offset_r + send_counts[r]) (bytes; offsets are the
  //! running sums of send_counts) to process r, for every r; returns what was
  //! received, ordered by source rank, with the byte count from each source in
  //! recv_counts. Messages of any size (no 2^31 limit).
  std::vector<std::byte> alltoallv_bytes(std::span<const std::byte> send,
                                         std::span<const std::size_t> send_counts,
                                         std::vector<std::size_t>& recv_counts) const;

  //! Typed all-to-all: send_counts[r] elements of T (consecutive in `send`,
  //! in rank order) go to process r. Returns the received elements by source
  //! rank; recv_counts (optional) gets the number from each source.
  template <class T>
  std::vector<T> alltoallv(std::span<const T> send, std::span<const std::size_t> send_counts,
                           std::vector<std::size_t>* recv_counts = nullptr) const {
    static_assert(std::is_trivially_copyable_v<T>);
    if (send_counts.size() != static_cast<std::size_t>(size_))
      throw std::invalid_argument("Communicator::alltoallv: one count per process needed");
    std::vector<std::size_t> bytes(send_counts.size());
    for (std::size_t r = 0; r < bytes.size(); ++r) bytes[r] = send_counts[r] * sizeof(T);
    std::vector<std::size_t> rb;
    const auto raw = alltoallv_bytes(std::as_bytes(send), bytes, rb);
    std::vector<T> out(raw.size() / sizeof(T));
    if (!raw.empty()) std::memcpy(out.data(), raw.data(), raw.size());
    if (recv_counts) {
      recv_counts->resize(rb.size());
      for (std::size_t r = 0; r < rb.size(); ++r) (*recv_counts)[r] = rb[r] / sizeof(T);
    }
    return out;
  }

  //! The backend's communicator (the MPI_Comm's bits; 0 for one process
  //! without MPI), for the backends of libraries that take one (FFTW-MPI,
  //! backend/slab_fft_mpi.cpp). Nothing else looks inside it.
  std::uintptr_t native_handle() const { return handle_; }

  //! Ends every process of the group with `status` (after an error on one
  //! process that the others cannot learn of; prefer collective error checks).
  [[noreturn]] void abort(int status) const;

  //! This process's communication so far (all copies of this communicator;
  //! zero on one process).
  const Traffic& traffic() const { return *traffic_; }

 private:
  friend class Session;
  Communicator(std::uintptr_t handle, int rank, int size)
      : handle_(handle), rank_(rank), size_(size) {}
  std::uintptr_t handle_ = 0;  //!< the backend's communicator (MPI_Comm), opaque here
  //! Shared by the copies; the calls are made by one thread (MPI_THREAD_FUNNELED).
  std::shared_ptr<Traffic> traffic_ = std::make_shared<Traffic>();
  int rank_ = 0;
  int size_ = 1;
};

//! Starts the process group for its lifetime (MPI_Init_thread with
//! MPI_THREAD_FUNNELED, MPI_Finalize on destruction; nothing in a serial
//! build). Make exactly one, in main(), before any other call here.
class Session {
 public:
  //! How a Session starts: always, or only when a launcher (mpirun, srun)
  //! started the process, so that a plain `virial run` does not pay for
  //! MPI's start-up and behaves as a serial build.
  enum class Start { Always, WhenLaunched };
  Session(int& argc, char**& argv, Start start = Start::Always);
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  ~Session();
  //! All processes of the run.
  Communicator world() const { return world_; }
  //! True when this build talks to other processes (MPI), false for the serial backend.
  static bool distributed_build();

  //! Called by a process that is ending on an error: waits up to `seconds`
  //! for every process of world() to call it too. True when all did (the
  //! error was raised on every process: an error agreed collectively, or the
  //! same bad input read by each); false when some did not come within the
  //! time (they wait in other calls for this process, which must then end
  //! them: Communicator::abort). It uses a communicator of its own, so that it
  //! never matches a call the other processes are waiting in. True at once
  //! for one process.
  bool all_failing(double seconds) const;

 private:
  Communicator world_{0, 0, 1};  //!< handle 0: no MPI (one process, plain copies)
  //! The backend's communicator of all_failing (a duplicate of world's).
  std::uintptr_t failures_ = 0;
  bool started_ = false;  //!< MPI was initialised here
};

//! True when `ok` holds on every process (one reduction): the collective way
//! to decide on an error so that no process is left waiting in a later call.
inline bool all_true(const Communicator& comm, bool ok) {
  return comm.allreduce(std::uint64_t{ok ? 0u : 1u}, Op::Max) == 0;
}

}  // namespace virial::parallel
