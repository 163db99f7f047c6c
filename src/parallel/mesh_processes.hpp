#pragma once
//! A Communicator's processes as those of the TreePM mesh
//! (gravity::MeshProcesses): the plane and particle messages go through the
//! Communicator, the transform is the backend's (backend/slab_fft.hpp).
#include <memory>

#include "gravity/periodic/mesh_processes.hpp"
#include "parallel/communicator.hpp"

namespace virial::parallel {

//! The mesh's processes: all of `comm`'s.
std::shared_ptr<const gravity::MeshProcesses> mesh_processes(const Communicator& comm);

}  // namespace virial::parallel
