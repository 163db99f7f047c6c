#pragma once
//! The cold collapsing lattice ball of the sink tests (tests/unit/integrate/
//! test_sink_run.cpp on one process, tests/mpi/test_distributed_sinks.cpp on
//! several against one).
#include <cstddef>
#include <vector>

#include "core/particle_store.hpp"

namespace virial::test_support {

//! A ball of radius 1 and mass 1 cut from a cubic lattice of spacing 0.2
//! (552 gas particles), falling in (v = -x / 2), cold (u = 1e-3); every
//! particle starts with smoothing length `h0` (0: the first density pass
//! finds it).
inline ParticleStore<3> cold_lattice_ball(double h0) {
  ParticleStore<3> s;
  std::vector<Vec<3>> x;
  for (int i = -5; i < 5; ++i)
    for (int j = -5; j < 5; ++j)
      for (int k = -5; k < 5; ++k) {
        const Vec<3> p = 0.2 * Vec<3>(i + 0.5, j + 0.5, k + 0.5);
        if (p.norm() < 1) x.push_back(p);
      }
  s.resize(x.size(), true);
  for (std::size_t i = 0; i < x.size(); ++i) {
    s.pos[i] = x[i];
    s.vel[i] = -0.5 * x[i];
    s.mass[i] = 1.0 / x.size();
    s.id[i] = i + 1;
    s.type[i] = ParticleType::Gas;
    s.u[i] = 1e-3;
    s.h[i] = h0;
  }
  return s;
}

}  // namespace virial::test_support
