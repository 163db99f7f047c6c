#pragma once
//! The slab transform of the TreePM mesh over a Communicator's processes.
//! CMake compiles one implementation, with the communicator's backend:
//! slab_fft_mpi.cpp (FFTW-MPI, fftw_mpi_plan_dft_r2c_3d on x-slabs with the
//! transposed k-space output) or slab_fft_serial.cpp (one process: FFTW's
//! serial plans).
#include <memory>

#include "gravity/periodic/mesh_processes.hpp"
#include "parallel/communicator.hpp"

namespace virial::parallel {

//! The transform of an n^3 mesh on comm's processes (collective).
std::unique_ptr<gravity::SlabFft> make_slab_fft(const Communicator& comm, int n);

}  // namespace virial::parallel
