#pragma once
//! Sink creation (Bate, Bonnell & Price 1995, MNRAS 277, 362, sec. 2.2;
//! docs/physics.md §24.2): a gas particle denser than sinks.density_threshold
//! becomes a sink together with its gas neighbours inside the accretion
//! radius r_acc when that group
//!   - is resolved: the candidate's kernel support h is below r_acc (the
//!     group holds its SPH neighbours; Phantom's creation test asks the same,
//!     2h < h_acc with its h half our support radius);
//!   - is converging: div v < 0 at the candidate, whose step ends now
//!     (members in mid-step count with the state the drift predicted);
//!   - is collapsing, not bouncing: div a < 0 at the candidate (the SPH
//!     estimate over its neighbours of the total accelerations' divergence;
//!     one of BBP95's tests);
//!   - is thermally bound enough: alpha = E_therm / |E_grav| <= 1/2;
//!   - with rotation: alpha + beta <= 1, beta = E_rot / |E_grav|;
//!   - is bound: E_kin + E_therm + E_grav < 0 (kinetic about its centre of mass);
//!   - has the candidate at its density peak (no member is denser; not the
//!     potential minimum, which an orbiting fragment's host moves off it:
//!     sinks/creation.cpp);
//!   - lies outside every existing sink's accretion radius.
//! E_grav is the group's own softened pair energy (gravity/softening.hpp),
//! E_rot = sum 1/2 m |dx x dv|^2 / |dx|^2 about the centre of mass; all
//! offsets are minimum-image in a periodic box. E_therm is sum m u for gas
//! that evolves its entropy and sum 3/2 m P / rho for isothermal and
//! barotropic gas (ThermalEnergy; docs/physics.md §24.2).
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "core/box.hpp"
#include "core/particle_store.hpp"
#include "sinks/sink_params.hpp"
#include "sinks/sink_physics.hpp"
#include "tree/octree.hpp"

namespace virial::sinks {

//! The energies of a candidate group (code units).
struct GroupEnergies {
  double therm = 0;  //!< sum m u
  double kin = 0;    //!< sum 1/2 m |v - v_cm|^2
  double rot = 0;    //!< sum 1/2 m |dx x dv|^2 / |dx|^2 (its rotational part)
  double grav = 0;   //!< sum over pairs G m_a m_b w(r_ab) / h_s (< 0)
  double alpha() const { return therm / -grav; }
  double beta() const { return rot / -grav; }
  double total() const { return kin + therm + grav; }
};

//! The energies of the particles `members` of the store, offsets taken from
//! members[0] (the candidate) to the nearest periodic image of each.
GroupEnergies group_energies(const ParticleStore<3>& s, const Box<3>& box,
                             std::span<const std::uint32_t> members, const Physics& g);

//! The SPH estimate of the divergence of the total acceleration at particle
//! i over its neighbours j in `members` (those within its kernel support
//! h_i), grad-h consistent like div v (sph/density.hpp):
//! div a_i = -(f_i / rho_i) sum_j m_j (a_i - a_j) . (x_i - x_j) dW/dr(r_ij, h_i) / r_ij,
//! offsets minimum-image. Needs g.kernel_gradient (std::invalid_argument otherwise).
double acceleration_divergence(const ParticleStore<3>& s, const Box<3>& box, std::size_t i,
                               std::span<const std::uint32_t> members, const Physics& g);

//! Why a candidate did or did not become a sink (tests, diagnostics).
enum class Verdict {
  Formed,
  NotDense,
  Unresolved,
  Diverging,
  AccelerationDiverging,
  NotActive,
  InsideSink,
  NotDensest,
  Hot,
  Rotating,
  Unbound
};

//! The verdict on gas particle i with its group `members` (i included).
Verdict judge(const ParticleStore<3>& s, const Box<3>& box, std::size_t i,
              std::span<const std::uint32_t> members, const SinkParams& p, const Physics& g,
              std::span<const std::uint8_t> active);

//! Forms sinks: candidates (active gas above the threshold) in order of
//! decreasing density; each that passes `judge` becomes a sink (it keeps its
//! ID; its group is absorbed, sinks/merge.hpp) and marks its members in
//! `removed`. `active` empty: every particle is active. The tree must be
//! current (gas neighbour search). Returns the number of sinks formed.
std::size_t form_sinks(ParticleStore<3>& s, const tree::Octree<3>& tree, const Box<3>& box,
                       const SinkParams& p, const Physics& g, std::span<const std::uint8_t> active,
                       std::vector<std::uint8_t>& removed);

//! Appends to `out` the indices of (at least) every gas particle of the store
//! within `radius` of `x` (callers filter by exact distance).
using NeighbourSearch =
    std::function<void(const Vec<3>& x, double radius, std::vector<std::uint32_t>& out)>;

//! form_sinks with the gas neighbours from `near` instead of a tree (the
//! distributed pass: integrate/distributed_sinks.cpp). A group's members are
//! taken in store order whatever order `near` gives them in.
std::size_t form_sinks(ParticleStore<3>& s, const NeighbourSearch& near, const Box<3>& box,
                       const SinkParams& p, const Physics& g, std::span<const std::uint8_t> active,
                       std::vector<std::uint8_t>& removed);

}  // namespace virial::sinks
