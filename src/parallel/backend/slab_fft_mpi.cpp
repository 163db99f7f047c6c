//! The slab transform on MPI processes (backend/slab_fft.hpp): FFTW-MPI's
//! in-place r2c/c2r plans of an n^3 mesh (FFTW manual, "Distributed-memory
//! FFTW with MPI"). Process r holds the x-planes that
//! fftw_mpi_local_size_3d_transposed gives it; the k-space output is
//! transposed (FFTW_MPI_TRANSPOSED_OUT/IN: planes of k_y, layout
//! [k_y][k_x][k_z]), which saves the two global transposes back to x-slabs.
#include <fftw3-mpi.h>
#include <mpi.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "parallel/backend/slab_fft.hpp"

namespace virial::parallel {
namespace {

MPI_Comm native(std::uintptr_t h) {
  MPI_Comm c;
  std::memcpy(&c, &h, sizeof c);
  return c;
}

//! FFTW-MPI's set-up, once per process, after FFTW's threads (its manual's order).
void init_fftw_mpi() {
  static std::once_flag once;
  std::call_once(once, [] {
    gravity::init_fftw_threads();
    fftw_mpi_init();
  });
}

class MpiSlabFft final : public gravity::SlabFft {
 public:
  MpiSlabFft(const Communicator& comm, int n) {
    init_fftw_mpi();
    const MPI_Comm c = native(comm.native_handle());
    const auto N = static_cast<std::ptrdiff_t>(n);
    std::ptrdiff_t nx = 0, x0 = 0, ny = 0, y0 = 0;
    // r2c: the complex array's dimensions n x n x (n/2 + 1).
    const std::ptrdiff_t alloc =
        fftw_mpi_local_size_3d_transposed(N, N, N / 2 + 1, c, &nx, &x0, &ny, &y0);
    // 2 doubles per complex value; a process without planes still gets a buffer.
    data_ = fftw_alloc_real(static_cast<std::size_t>(2 * std::max<std::ptrdiff_t>(alloc, 1)));
    if (!data_) throw RuntimeFailure("PM mesh: cannot allocate the FFT slab");
    fftw_plan_with_nthreads(omp_get_max_threads());
    auto* z = reinterpret_cast<fftw_complex*>(data_);
    forward_ =
        fftw_mpi_plan_dft_r2c_3d(N, N, N, data_, z, c, FFTW_ESTIMATE | FFTW_MPI_TRANSPOSED_OUT);
    backward_ =
        fftw_mpi_plan_dft_c2r_3d(N, N, N, z, data_, c, FFTW_ESTIMATE | FFTW_MPI_TRANSPOSED_IN);
    if (!forward_ || !backward_) {
      release();
      throw RuntimeFailure("PM mesh: FFTW-MPI could not make its plans");
    }
    // Every process's planes (to route particles and ghost planes).
    const std::vector<std::int64_t> starts = gather(comm, x0, nx);  // x0, nx of every rank
    layout_.n = n;
    const std::size_t P = starts.size() / 2;
    layout_.x_start.assign(P + 1, 0);
    for (std::size_t r = 0; r < P; ++r) {
      // A process without planes may report any start (FFTW gives 0).
      if (starts[2 * r + 1] > 0 && starts[2 * r] != layout_.x_start[r])
        throw RuntimeFailure("PM mesh: FFTW-MPI's slabs are not contiguous in rank order");
      layout_.x_start[r + 1] = layout_.x_start[r] + static_cast<int>(starts[2 * r + 1]);
    }
    if (layout_.x_start[P] != n)
      throw RuntimeFailure("PM mesh: FFTW-MPI's slabs do not cover the mesh");
    layout_.k0 = static_cast<int>(y0);
    layout_.k1 = static_cast<int>(y0 + ny);
    layout_.transposed = true;
  }
  ~MpiSlabFft() override { release(); }
  MpiSlabFft(const MpiSlabFft&) = delete;
  MpiSlabFft& operator=(const MpiSlabFft&) = delete;

  const gravity::SlabLayout& layout() const override { return layout_; }
  double* data() override { return data_; }
  void forward() override { fftw_execute(forward_); }
  void backward() override { fftw_execute(backward_); }

 private:
  static std::vector<std::int64_t> gather(const Communicator& comm, std::ptrdiff_t x0,
                                          std::ptrdiff_t nx) {
    const auto all = comm.allgather(std::array<std::int64_t, 2>{x0, nx});
    std::vector<std::int64_t> flat;
    for (const auto& a : all) flat.insert(flat.end(), a.begin(), a.end());
    return flat;
  }
  void release() {
    if (forward_) fftw_destroy_plan(forward_);
    if (backward_) fftw_destroy_plan(backward_);
    fftw_free(data_);
    forward_ = backward_ = nullptr;
    data_ = nullptr;
  }
  gravity::SlabLayout layout_;
  double* data_ = nullptr;
  fftw_plan forward_ = nullptr, backward_ = nullptr;
};

}  // namespace

std::unique_ptr<gravity::SlabFft> make_slab_fft(const Communicator& comm, int n) {
  // Handle 0: one process that did not start MPI (communicator_mpi.cpp).
  if (comm.native_handle() == 0) return gravity::serial_slab_fft(n);
  return std::make_unique<MpiSlabFft>(comm, n);
}

}  // namespace virial::parallel
