#pragma once
//! Particle-mesh long-range gravity of TreePM (Springel 2005, MNRAS 364,
//! 1105, sec. 3; Hockney & Eastwood 1988; docs/physics.md "Periodic
//! gravity"): masses assigned to an n^3 mesh over the periodic cube (CIC or
//! TSC), FFTW real-to-complex transforms, the Green's function
//! -4 pi G exp(-k^2 r_s^2) / k^2 divided by the square of the assignment
//! window (deconvolving assignment and interpolation), the potential's
//! gradient by 4-point finite differences or in k space, and interpolation
//! back to the particles with the same window. The k = 0 mode is the limit
//! 4 pi G r_s^2 rho_mean of the long-range Green's function, so that mesh +
//! short range has zero mean over the box (a neutralising background).
//!
//! On several processes (MeshProcesses) the mesh lies on slabs of x-planes,
//! one per process, transformed by FFTW-MPI: each particle's mass and
//! position go to the owners of the planes its window touches, each owner
//! assigns them on its planes, transforms, and interpolates its planes'
//! share of the field, which goes back to the particle's process and is
//! summed there (docs/notes/parallel.md "TreePM on slabs"). Memory per
//! process: its slab plus 8 ghost planes, ~n^3 / P.
#include <memory>
#include <vector>

#include "core/vec.hpp"
#include "gravity/periodic/mesh_processes.hpp"
#include "gravity/periodic/short_range.hpp"

namespace virial::gravity {

//! Mass assignment / force interpolation window.
enum class MassAssignment {
  Cic,  //!< cloud in cell: 2^3 mesh points, window sinc^2 per axis
  Tsc,  //!< triangular shaped cloud: 3^3 mesh points, window sinc^3 per axis
};

//! How the mesh force is obtained from the mesh potential.
enum class MeshGradient {
  FourPoint,  //!< 4-point finite differences of the potential (GADGET-2); one inverse FFT
  Spectral,   //!< -i k phi_k per axis; three more inverse FFTs
};

//! Choices of the mesh solver.
struct PmOptions {
  int grid = 64;                     //!< mesh points per side (>= 8)
  double split_cells = kSplitCells;  //!< r_s in mesh cells (GADGET-2 ASMTH)
  MassAssignment assignment = MassAssignment::Tsc;
  MeshGradient gradient = MeshGradient::Spectral;
  //! Interlacing (Hockney & Eastwood 1988, sec. 7-8): average with a second
  //! mesh shifted by half a cell along every axis, cancelling the leading
  //! aliasing errors; twice the mesh work.
  bool interlace = true;
};

//! The x-planes [x0, x1) of an n^3 mesh that this process owns.
struct MeshSlab {
  int n = 0, x0 = 0, x1 = 0;
  //! Number of owned planes.
  int planes() const { return x1 - x0; }
};

//! Long-range (mesh) part of the TreePM force in a periodic cube.
class PmSolver {
 public:
  //! A solver for a cube of side box [L]; FFTW plans are made here (FFTW's
  //! threads: as many as OpenMP's current maximum). With `processes` the
  //! mesh is shared by them on slabs, and the plans are made (collectively)
  //! at the first long_range(). Throws InputError for grid < 8 or box <= 0.
  PmSolver(double box, const PmOptions& options,
           std::shared_ptr<const MeshProcesses> processes = nullptr);
  ~PmSolver();
  PmSolver(const PmSolver&) = delete;
  PmSolver& operator=(const PmSolver&) = delete;

  //! Split scale r_s = split_cells * box / grid [L].
  double split_scale() const { return r_s_; }
  //! Mesh spacing box / grid [L].
  double cell() const { return cell_; }
  //! The planes this process owns (several processes: none before the first long_range()).
  const MeshSlab& slab() const { return slab_; }

  //! Sets acc[i] [L/T^2] and pot[i] [L^2/T^2] to the long-range field at
  //! pos[i] of all the masses mass[j] [M] (positions are wrapped into the
  //! box) with gravitational constant G; a particle's own long-range term is
  //! included (the periodic images count). acc and pot are resized. Several
  //! processes: collective; each gives its own particles and gets their
  //! field from all processes' masses.
  void long_range(const std::vector<Vec<3>>& pos, const std::vector<double>& mass, double G,
                  std::vector<Vec<3>>& acc, std::vector<double>& pot);

 private:
  static constexpr int kGhost = 4;  //!< ghost planes per side: TSC reach 2 + 4-point stencil 2
  static constexpr int kOutside = -(1 << 30);  //!< local_first(): the window misses this slab

  //! Flat index of local plane lx (0 = x0 - kGhost), row y, column z of the ghosted mesh.
  std::size_t at(int lx, int y, int z) const {
    return (static_cast<std::size_t>(lx) * n_ + y) * n_ + z;
  }
  void set_up(std::unique_ptr<SlabFft> fft);
  int local_first(int i0, int wd) const;
  bool owns(int lx) const;
  void meshes(const std::vector<Vec<3>>& pos, const std::vector<double>& mass, double G,
              std::vector<Vec<3>>& acc, std::vector<double>& pot);
  void distributed_meshes(const std::vector<Vec<3>>& pos, const std::vector<double>& mass, double G,
                          std::vector<Vec<3>>& acc, std::vector<double>& pot);
  void fill_ghosts_from_neighbours();
  void one_mesh(const std::vector<Vec<3>>& pos, const std::vector<double>& mass, double G,
                double shift, std::vector<Vec<3>>& acc, std::vector<double>& pot);
  void assign(const std::vector<Vec<3>>& pos, const std::vector<double>& mass);
  void fold_ghosts();
  void fill_ghosts();
  void apply_green(double G);
  void interpolate(const std::vector<Vec<3>>& pos, std::vector<Vec<3>>& acc,
                   std::vector<double>& pot, int component) const;
  void copy_to_fft();
  void copy_from_fft();

  PmOptions opt_;
  int n_;
  double box_, cell_, r_s_;
  MeshSlab slab_;
  bool full_ = true;          //!< the slab is the whole mesh (one process)
  std::vector<int> wrap_;     //!< k mod n for k in [-kGhost, n + kGhost), at k + kGhost
  std::vector<double> mesh_;  //!< ghosted real mesh: density, then potential or a force component
  std::unique_ptr<SlabFft> fft_;  //!< in-place r2c transform of this slab
  std::vector<double> phik_;      //!< saved potential spectrum (spectral gradient)
  double shift_ = 0.0;            //!< offset [cells] of the mesh being computed (interlacing)
  std::shared_ptr<const MeshProcesses> procs_;  //!< several processes (null: one)
};

}  // namespace virial::gravity
