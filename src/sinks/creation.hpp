#pragma once
//! Sink creation (Bate, Bonnell & Price 1995, MNRAS 277, 362, sec. 2.2;
//! docs/physics.md §24.2): a gas particle denser than sinks.density_threshold
//! becomes a sink together with its gas neighbours inside the accretion
//! radius r_acc when that group
//!   - is converging: div v < 0 at the candidate;
//!   - is thermally bound enough: alpha = E_therm / |E_grav| <= 1/2;
//!   - with rotation: alpha + beta <= 1, beta = E_rot / |E_grav|;
//!   - is bound: E_kin + E_therm + E_grav < 0 (kinetic about its centre of mass);
//!   - has the candidate at its potential minimum (no member denser than the
//!     threshold has a lower Phi);
//!   - lies outside every existing sink's accretion radius.
//! E_grav is the group's own softened pair energy (gravity/softening.hpp),
//! E_rot = sum 1/2 m |dx x dv|^2 / |dx|^2 about the centre of mass.
#include <cstdint>
#include <span>
#include <vector>

#include "core/box.hpp"
#include "core/particle_store.hpp"
#include "sinks/sink_params.hpp"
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

//! The energies of the particles `members` of the store.
GroupEnergies group_energies(const ParticleStore<3>& s, std::span<const std::uint32_t> members,
                             double G, double softening);

//! Why a candidate did or did not become a sink (tests, diagnostics).
enum class Verdict {
  Formed,
  NotDense,
  Diverging,
  NotActive,
  InsideSink,
  NotMinimum,
  Hot,
  Rotating,
  Unbound
};

//! Physics of gravity the tests need: G and the Plummer-equivalent softening.
struct Gravity {
  double G = 1;
  double softening = 0;
};

//! The verdict on gas particle i with its group `members` (i included).
Verdict judge(const ParticleStore<3>& s, std::size_t i, std::span<const std::uint32_t> members,
              const SinkParams& p, const Gravity& g, std::span<const std::uint8_t> active);

//! Forms sinks: candidates (active gas above the threshold) in order of
//! decreasing density; each that passes `judge` becomes a sink (it keeps its
//! ID; its group is absorbed, sinks/merge.hpp) and marks its members in
//! `removed`. `active` empty: every particle is active. The tree must be
//! current (gas neighbour search). Returns the number of sinks formed.
std::size_t form_sinks(ParticleStore<3>& s, const tree::Octree<3>& tree, const Box<3>& box,
                       const SinkParams& p, const Gravity& g, std::span<const std::uint8_t> active,
                       std::vector<std::uint8_t>& removed);

}  // namespace virial::sinks
