#pragma once
//! The processes that share one TreePM mesh, as the mesh solver sees them
//! (docs/notes/parallel.md "TreePM on slabs"). The mesh is cut into slabs of
//! x-planes, one per process; the transform is FFTW's slab-decomposed one.
//! gravity/ only declares the interface: parallel/mesh_processes.* implements
//! it over parallel::Communicator and the FFTW-MPI backend (the gravity
//! module does not link MPI). Without it (one process) PmSolver makes its
//! own one-slab transform (serial_slab_fft).
#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace virial::gravity {

//! Where the slabs of an n^3 mesh lie: process r owns the x-planes
//! [x_start[r], x_start[r + 1]) of the real mesh; in k space this process
//! holds the planes [k0, k1) of the outer index, which is k_y when
//! `transposed` (FFTW_MPI_TRANSPOSED_OUT: layout [k_y][k_x][k_z]) and k_x
//! otherwise ([k_x][k_y][k_z]).
struct SlabLayout {
  int n = 0;
  std::vector<int> x_start;  //!< size P + 1, x_start[0] = 0, x_start[P] = n
  int k0 = 0, k1 = 0;
  bool transposed = false;
};

//! One in-place real-to-complex transform pair of an n^3 mesh on slabs.
//! The real data are this process's planes x n x 2 (n/2 + 1) doubles
//! (FFTW's padded in-place rows); the complex data (k1 - k0) x n x (n/2 + 1)
//! in the layout's order. forward() and backward() are collective.
class SlabFft {
 public:
  virtual ~SlabFft() = default;
  virtual const SlabLayout& layout() const = 0;
  virtual double* data() = 0;
  virtual void forward() = 0;   //!< r2c in place
  virtual void backward() = 0;  //!< c2r in place, unnormalised (n^3 times the input)
};

//! The one-process transform (FFTW's serial plans with its OpenMP threads).
std::unique_ptr<SlabFft> serial_slab_fft(int n);

//! Switches on FFTW's threads, once per process (FFTW keeps global planner
//! state; FFTW-MPI wants this before fftw_mpi_init).
void init_fftw_threads();

//! The group of processes of one mesh. Every call is collective.
class MeshProcesses {
 public:
  virtual ~MeshProcesses() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  //! The slab transform of an n^3 mesh over these processes.
  virtual std::unique_ptr<SlabFft> transform(int n) const = 0;
  //! Sum over the processes, in place.
  virtual void sum(std::span<double> v) const = 0;
  //! send[...] in rank order, send_counts[r] doubles to process r; returns
  //! what arrived by source rank, recv_counts[r] doubles from process r.
  virtual std::vector<double> exchange(std::span<const double> send,
                                       std::span<const std::size_t> send_counts,
                                       std::vector<std::size_t>& recv_counts) const = 0;
};

}  // namespace virial::gravity
