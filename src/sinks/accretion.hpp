#pragma once
//! Accretion onto sinks (Bate, Bonnell & Price 1995, sec. 2.3; docs/physics.md
//! §24.3): an active gas particle inside a sink's accretion radius r_acc is
//! absorbed (sinks/merge.hpp) when their relative two-body orbit, M = m_s + m,
//! in the softened potential that gravity moves them in (sinks/sink_physics.hpp)
//!   - is bound: e = |dv|^2 / 2 + G M w(r / h_s) / h_s < 0, and
//!   - has less specific angular momentum than a circular orbit at r_acc,
//!     |dx x dv|^2 < G M g(r_acc) r_acc^4 (G M r_acc when r_acc >= h_s);
//! of several sinks it goes to the one it is most bound to. Only sinks whose
//! step ends now (active) accrete. Separations are minimum-image in a
//! periodic box.
#include <cstdint>
#include <span>
#include <vector>

#include "core/box.hpp"
#include "core/particle_store.hpp"
#include "sinks/sink_physics.hpp"

namespace virial::sinks {

//! For every gas particle: the index of the sink that takes it, or -1. Sinks
//! and gas as they are now (the order of accretion within a pass does not
//! change who goes where).
std::vector<std::int64_t> accretion_targets(const ParticleStore<3>& s, const Box<3>& box,
                                            const Physics& g, std::span<const std::uint8_t> active,
                                            std::span<const std::uint8_t> removed);

//! Absorbs the targets' gas into their sinks in store order and marks it in
//! `removed`. Returns the number of particles accreted.
std::size_t accrete(ParticleStore<3>& s, const Box<3>& box, const Physics& g,
                    std::span<const std::uint8_t> active, std::vector<std::uint8_t>& removed);

}  // namespace virial::sinks
