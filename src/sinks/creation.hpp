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

//! Where the thermal energy of a member comes from.
enum class ThermalEnergy {
  //! u, evolved with the entropy (adiabatic gas).
  Evolved,
  //! 3/2 P / rho: the thermal energy of gas at the temperature kT / (mu m_H) =
  //! P / rho with three degrees of freedom. For isothermal and barotropic gas
  //! the store's u = P / ((gamma - 1) rho) is a bookkeeping value of the
  //! high-density gamma (sph/eos.hpp), 5/3 too large for gamma = 1.4; BBP95's
  //! alpha <= 1/2 is the Jeans criterion with E_therm = 3/2 M c_s^2 (a
  //! uniform sphere has alpha = 5 R c_s^2 / (2 G M)); Phantom's creation
  //! test uses 3/2 P / rho for isothermal gas too.
  FromPressure
};

//! Physics the creation tests need: G, the Plummer-equivalent softening, the
//! thermal energy's source.
struct Physics {
  double G = 1;
  double softening = 0;
  ThermalEnergy thermal = ThermalEnergy::Evolved;
};

//! The energies of the particles `members` of the store, offsets taken from
//! members[0] (the candidate) to the nearest periodic image of each.
GroupEnergies group_energies(const ParticleStore<3>& s, const Box<3>& box,
                             std::span<const std::uint32_t> members, const Physics& g);

//! Why a candidate did or did not become a sink (tests, diagnostics).
enum class Verdict {
  Formed,
  NotDense,
  Unresolved,
  Diverging,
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
