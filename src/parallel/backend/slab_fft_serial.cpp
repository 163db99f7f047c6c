//! The slab transform without MPI (backend/slab_fft.hpp): one process, one
//! slab of all planes.
#include <stdexcept>

#include "parallel/backend/slab_fft.hpp"

namespace virial::parallel {

std::unique_ptr<gravity::SlabFft> make_slab_fft(const Communicator& comm, int n) {
  if (comm.size() != 1)
    throw std::logic_error("make_slab_fft: several processes in a build without MPI");
  return gravity::serial_slab_fft(n);
}

}  // namespace virial::parallel
