//! parallel/mesh_processes.hpp.
#include "parallel/mesh_processes.hpp"

#include "parallel/backend/slab_fft.hpp"

namespace virial::parallel {
namespace {

class CommunicatorMesh final : public gravity::MeshProcesses {
 public:
  explicit CommunicatorMesh(const Communicator& comm) : comm_(comm) {}
  int rank() const override { return comm_.rank(); }
  int size() const override { return comm_.size(); }
  std::unique_ptr<gravity::SlabFft> transform(int n) const override {
    return make_slab_fft(comm_, n);
  }
  void sum(std::span<double> v) const override { comm_.allreduce(v, Op::Sum); }
  std::vector<double> exchange(std::span<const double> send,
                               std::span<const std::size_t> send_counts,
                               std::vector<std::size_t>& recv_counts) const override {
    return comm_.alltoallv<double>(send, send_counts, &recv_counts);
  }

 private:
  Communicator comm_;
};

}  // namespace

std::shared_ptr<const gravity::MeshProcesses> mesh_processes(const Communicator& comm) {
  return std::make_shared<CommunicatorMesh>(comm);
}

}  // namespace virial::parallel
