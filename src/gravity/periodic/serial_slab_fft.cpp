//! The one-process slab transform (gravity/periodic/mesh_processes.hpp):
//! one slab of all n planes, FFTW's serial in-place r2c/c2r plans.
#include <fftw3.h>
#include <omp.h>

#include <mutex>

#include "core/errors.hpp"
#include "gravity/periodic/mesh_processes.hpp"

namespace virial::gravity {

void init_fftw_threads() {
  static std::once_flag once;
  std::call_once(once, [] { fftw_init_threads(); });
}

namespace {

class SerialSlabFft final : public SlabFft {
 public:
  explicit SerialSlabFft(int n) {
    layout_.n = n;
    layout_.x_start = {0, n};
    layout_.k0 = 0;
    layout_.k1 = n;
    layout_.transposed = false;
    const std::size_t nfft = static_cast<std::size_t>(n) * n * 2 * (n / 2 + 1);
    data_ = static_cast<double*>(fftw_malloc(nfft * sizeof(double)));
    if (!data_) throw RuntimeFailure("PM mesh: cannot allocate the FFT buffer");
    init_fftw_threads();
    fftw_plan_with_nthreads(omp_get_max_threads());
    auto* c = reinterpret_cast<fftw_complex*>(data_);
    forward_ = fftw_plan_dft_r2c_3d(n, n, n, data_, c, FFTW_ESTIMATE);
    backward_ = fftw_plan_dft_c2r_3d(n, n, n, c, data_, FFTW_ESTIMATE);
    if (!forward_ || !backward_) {
      release();
      throw RuntimeFailure("PM mesh: FFTW could not make its plans");
    }
  }
  ~SerialSlabFft() override { release(); }
  SerialSlabFft(const SerialSlabFft&) = delete;
  SerialSlabFft& operator=(const SerialSlabFft&) = delete;

  const SlabLayout& layout() const override { return layout_; }
  double* data() override { return data_; }
  void forward() override { fftw_execute(forward_); }
  void backward() override { fftw_execute(backward_); }

 private:
  void release() {
    if (forward_) fftw_destroy_plan(forward_);
    if (backward_) fftw_destroy_plan(backward_);
    fftw_free(data_);
    forward_ = backward_ = nullptr;
    data_ = nullptr;
  }
  SlabLayout layout_;
  double* data_ = nullptr;
  fftw_plan forward_ = nullptr, backward_ = nullptr;
};

}  // namespace

std::unique_ptr<SlabFft> serial_slab_fft(int n) {
  return std::make_unique<SerialSlabFft>(n);
}

}  // namespace virial::gravity
