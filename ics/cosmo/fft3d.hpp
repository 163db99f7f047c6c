#pragma once
//! A real <-> complex 3D FFT of an n^3 periodic grid whose result does not
//! depend on the number of OpenMP threads: the transform is done as 2D FFTs
//! of the x-planes and 1D FFTs along x, each piece by the same FFTW plan
//! (FFTW's new-array execute), OpenMP over planes and rows. FFTW's own
//! threads are not used (their plans change with the thread count).
#include <fftw3.h>

#include <complex>
#include <cstddef>

namespace virial::ics::cosmo {

//! An n^3 grid stored in place for the transforms: real values at
//! (x, y, z) in padded rows of 2 (n/2 + 1) doubles; after forward() the
//! complex modes (kx, ky, kz), kz in [0, n/2], at flat complex index
//! (kx n + ky) (n/2 + 1) + kz. Index i stands for the point i L / n (real
//! space) or the wave number 2 pi m / L, m = i for i <= n/2 else i - n.
class Grid {
 public:
  //! An n^3 grid of zeros (n >= 2).
  explicit Grid(int n);
  ~Grid();
  Grid(const Grid&) = delete;
  Grid& operator=(const Grid&) = delete;
  Grid(Grid&& o) noexcept;

  //! Points per side.
  int n() const { return n_; }
  //! n/2 + 1: complex modes along z.
  int nzc() const { return n_ / 2 + 1; }
  //! Real value at (x, y, z), 0 <= x, y, z < n.
  double& real(int x, int y, int z) { return data_[(std::size_t(x) * n_ + y) * 2 * nzc() + z]; }
  double real(int x, int y, int z) const {
    return data_[(std::size_t(x) * n_ + y) * 2 * nzc() + z];
  }
  //! Complex mode (kx, ky, kz), 0 <= kz <= n/2.
  std::complex<double>& mode(int kx, int ky, int kz) {
    return reinterpret_cast<std::complex<double>*>(data_)[(std::size_t(kx) * n_ + ky) * nzc() + kz];
  }
  const std::complex<double>& mode(int kx, int ky, int kz) const {
    return reinterpret_cast<const std::complex<double>*>(
        data_)[(std::size_t(kx) * n_ + ky) * nzc() + kz];
  }
  //! Signed frequency m of index i: i for i <= n/2, else i - n.
  int freq(int i) const { return i <= n_ / 2 ? i : i - n_; }
  //! True for the mode (kx, ky, kz) with a Nyquist frequency |m| = n/2 on
  //! any axis. Only even grids have one: on an odd grid every mode up to
  //! |m| = (n - 1)/2 is a real pair of waves and is kept.
  bool has_nyquist(int kx, int ky, int kz) const {
    return 2 * kx == n_ || 2 * ky == n_ || 2 * kz == n_;
  }
  //! The in-place buffer (n^2 * 2 (n/2 + 1) doubles, fftw_malloc'ed).
  double* data() { return data_; }

 private:
  int n_;
  double* data_;
};

//! FFTW plans for one grid size; execute from one thread at a time.
class Fft3d {
 public:
  //! Plans for an n^3 grid (FFTW_ESTIMATE: the data are not touched).
  explicit Fft3d(int n);
  ~Fft3d();
  Fft3d(const Fft3d&) = delete;
  Fft3d& operator=(const Fft3d&) = delete;

  //! In place: modes c_k = sum_x f(x) exp(-i k x) (unnormalised).
  void forward(Grid& g) const;
  //! In place: f(x) = sum_k c_k exp(+i k x) over the full (Hermitian) set of
  //! modes (unnormalised, so forward then backward multiplies by n^3).
  void backward(Grid& g) const;

 private:
  int n_;
  fftw_plan plane_r2c_ = nullptr, plane_c2r_ = nullptr;  //!< one x-plane, y and z
  fftw_plan line_fwd_ = nullptr, line_bwd_ = nullptr;    //!< along x, the n/2+1 kz of one ky
};

}  // namespace virial::ics::cosmo
