#pragma once
//! The particle store: one contiguous array per field (struct of arrays),
//! every field declared once, with its snapshot name and units, in
//! `for_each_field`. Snapshot I/O, reordering and resizing are generated from
//! that one list. Fields come in groups (FieldGroup) that are allocated only
//! while the run uses them, so that a particle costs the memory of the
//! physics the run has (docs/notes/memory.md).
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <stdexcept>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/dims.hpp"
#include "core/units.hpp"
#include "core/vec.hpp"

namespace virial {

//! Which particles carry a field.
enum class FieldScope : std::uint8_t {
  All,      //!< every particle type
  GasOnly,  //!< only gas (allocated only when the store holds gas)
  //! only sinks in files (PartType3); allocated for every particle (0 for
  //! others) in stores with sinks or runs that may form them (FieldGroup::Sinks)
  SinkOnly,
  //! only stars in files (PartType4); allocated for every particle in stores
  //! with stars or runs that may form them (FieldGroup::Stars)
  StarOnly,
  //! stars in files and, in snapshots of runs with star formation, gas too;
  //! allocated as StarOnly
  StarAndFormingGas,
};

//! When a field is allocated: the fields of a group have size() entries while
//! the store holds the group and none otherwise.
enum class FieldGroup : std::uint8_t {
  Common,     //!< every store: positions, velocities, gravity, the time bins
  Gas,        //!< stores with gas (FieldScope::GasOnly)
  LongRange,  //!< TreePM runs: the mesh's field between PM steps
  Sinks,      //!< runs with sink particles (FieldScope::SinkOnly)
  Stars,      //!< runs with stars or star formation (FieldScope::StarOnly, StarAndFormingGas)
  Magnetic,   //!< runs with magnetic fields ([mhd]): gas-only fields of src/mhd
  //! 1D and 2D runs with magnetic fields: the gas's velocity components out
  //! of the run's dimensions, which the field's tension accelerates (1.5D /
  //! 2.5D MHD, docs/physics.md §30.1)
  OutOfPlane,
};

//! A set of field groups; Common is always in it.
class FieldGroups {
 public:
  constexpr FieldGroups() = default;
  constexpr FieldGroups(std::initializer_list<FieldGroup> groups) {
    for (auto g : groups) bits_ |= bit(g);
  }
  constexpr bool has(FieldGroup g) const { return (bits_ & bit(g)) != 0; }
  constexpr FieldGroups with(FieldGroup g, bool on = true) const {
    FieldGroups r = *this;
    r.bits_ = on ? (bits_ | bit(g)) : (bits_ & ~bit(g));
    r.bits_ |= bit(FieldGroup::Common);
    return r;
  }
  constexpr FieldGroups operator|(FieldGroups o) const {
    FieldGroups r;
    r.bits_ = bits_ | o.bits_;
    return r;
  }
  constexpr bool operator==(const FieldGroups&) const = default;
  //! The set as bits (for reductions over processes) and back.
  constexpr std::uint64_t bits() const { return bits_; }
  static constexpr FieldGroups from_bits(std::uint64_t b) {
    FieldGroups r;
    r.bits_ = static_cast<std::uint8_t>(b) | bit(FieldGroup::Common);
    return r;
  }

 private:
  static constexpr std::uint8_t bit(FieldGroup g) {
    return static_cast<std::uint8_t>(1u << static_cast<unsigned>(g));
  }
  std::uint8_t bits_ = bit(FieldGroup::Common);
};

//! The zero of a field's element (Eigen's default constructor leaves it unset).
template <class T>
T zero_value() {
  if constexpr (requires { T::Zero(); })
    return T::Zero();
  else
    return T{};
}

//! Static description of one field of the store.
struct FieldInfo {
  std::string_view member;       //!< C++ member name (for messages)
  std::string_view dataset;      //!< HDF5 dataset name; empty: not in snapshots
  std::string_view description;  //!< one line for the snapshot attribute
  Dimensions dims;               //!< physical dimensions in code units (at gamma = 0, see below)
  FieldScope scope = FieldScope::All;
  bool required_in_ic = false;  //!< an IC file must provide it (gas-only fields: for gas)
  //! Exponents added per unit of the adiabatic index gamma, for fields whose
  //! dimensions depend on it: the entropic function A = P / rho^gamma has
  //! dims {2 - D, 1, -2} + gamma {D, -1, 0}, i.e. L^(D gamma + 2 - D)
  //! M^(1 - gamma) t^-2 (in 3D L^(3 gamma - 1) M^(1 - gamma) t^-2).
  Dimensions per_gamma = {};
  //! The group of a field of scope All, or of a gas-only field that only
  //! some gas physics allocates (Magnetic); Common: the one its scope implies.
  FieldGroup common_group = FieldGroup::Common;
  //! A vector whose snapshot columns d >= Dim carry the gas velocities out of
  //! a 1D / 2D run's dimensions (vel_out, FieldGroup::OutOfPlane) when the
  //! store holds them, and 0 otherwise: the velocities.
  bool columns_beyond_dim_from_vel_out = false;

  //! The group whose presence allocates the field.
  constexpr FieldGroup group() const {
    switch (scope) {
      case FieldScope::GasOnly:
        return common_group == FieldGroup::Common ? FieldGroup::Gas : common_group;
      case FieldScope::SinkOnly:
        return FieldGroup::Sinks;
      case FieldScope::StarOnly:
      case FieldScope::StarAndFormingGas:
        return FieldGroup::Stars;
      case FieldScope::All:
        break;
    }
    return common_group;
  }

  //! The field's dimensions for a gas of adiabatic index gamma.
  Dimensions dims_at(double gamma) const {
    return {dims.length + gamma * per_gamma.length, dims.mass + gamma * per_gamma.mass,
            dims.time + gamma * per_gamma.time};
  }
};

//! Struct of arrays of particle data in Dim dimensions. Holds fields only,
//! never parameters. The fields of a group (FieldGroup) have size() entries
//! while the store holds the group and are empty otherwise: gravity-only runs
//! carry no gas fields, runs without sinks no sink fields, and so on.
template <int Dim>
class ParticleStore {
 public:
  using V = Vec<Dim>;

  // --- fields for every particle type ---
  std::vector<V> pos;              //!< position [L]
  std::vector<V> vel;              //!< velocity [L/T]
  std::vector<V> acc;              //!< total acceleration [L/T^2]
  std::vector<V> acc_grav;         //!< gravitational acceleration [L/T^2] (relative opening)
  std::vector<double> mass;        //!< mass [M]
  std::vector<double> potential;   //!< specific gravitational potential [L^2/T^2]
  std::vector<std::uint64_t> id;   //!< unique particle ID
  std::vector<ParticleType> type;  //!< gas, collisionless, sink or star
  std::vector<V>
      pos_at_build;  //!< position when the tree was last built [L] (rebuild test, restarts)
  // --- integrator state (not in snapshots; in checkpoints) ---
  std::vector<V> vel_half;  //!< velocity after the opening half-kick of the current step [L/T]
  //! The potential's mean rate of change over the last step [L^2/T^3], its
  //! second derivative from the last two steps [L^2/T^4], and that step's
  //! length [T]: they predict the potential (E_pot) of particles in mid-step.
  std::vector<double> potential_rate, potential_curvature, potential_step;
  //! Start and end of the particle's current step on the integer timeline
  //! (integrate/time_bins.hpp); equal when the step has ended.
  std::vector<std::uint64_t> ti_begin, ti_end;
  //! TreePM with individual steps (GADGET-2's PM step): the long-range
  //! acceleration [L/T^2] and potential [L^2/T^2] from the last mesh solve,
  //! and the displacement since then [L] (FieldGroup::LongRange: empty in
  //! runs whose gravity has no long-range part).
  std::vector<V> acc_long;
  std::vector<double> potential_long;
  std::vector<V> drift_since_pm;
  //! The cost of the particle's last force evaluation, in interactions:
  //! its gravity walk's particle-particle and particle-node interactions plus
  //! its SPH force pass's neighbour pairs times sph::kPairCost (0: never
  //! measured). Times the evaluation rate it is the decomposition's work
  //! weight (GADGET-4's GravCost; docs/notes/parallel.md "Decomposition by work").
  std::vector<double> force_cost;
  // --- gas-only fields ---
  std::vector<double> h;             //!< smoothing length = kernel support radius [L]
  std::vector<double> rho;           //!< SPH density [M/L^Dim]
  std::vector<double> entropy;       //!< A in P = A rho^gamma [M^(1-gamma) L^(D gamma+2-D) T^-2]
  std::vector<double> dentropy_dt;   //!< dA/dt from viscosity [A/T]
  std::vector<double> u;             //!< specific internal energy [L^2/T^2]
  std::vector<double> pressure;      //!< pressure [M L^(2-Dim) T^-2]
  std::vector<double> grad_h;        //!< grad-h factor f_i (docs/physics.md §3)
  std::vector<double> div_v;         //!< velocity divergence [1/T]
  std::vector<double> curl_v;        //!< |curl v| [1/T]
  std::vector<double> v_sig;         //!< max signal velocity over neighbours [L/T]
  std::vector<double> entropy_half;  //!< A after the opening half-kick of the current step
  //! Time-step limiter (sph::StepLimiterData), gathered by the last force
  //! computation: the smallest neighbour step, and the time within which a
  //! shorter-stepped neighbour wants the particle's step to end [T].
  std::vector<double> dt_neighbours, dt_wake;
  //! Per-particle artificial viscosity coefficient alpha_i (the Cullen &
  //! Dehnen 2010 switch evolves it; the constant-alpha variants hold
  //! hydro.alpha), and what the switch remembers of the particle's last
  //! update: its div v [1/T] and the time of that update [T]. visc_limiter is
  //! the shear limiter xi_i of the last density pass (sph/cullen_dehnen.hpp).
  std::vector<double> alpha_visc, div_v_prev, t_div_v_prev, visc_limiter;
  //! Artificial conduction (sph/conduction.hpp): the switch alpha_u, and the
  //! source h |lap u| / sqrt(u) [1/T] of its next update, from the last force pass.
  std::vector<double> alpha_cond, alpha_cond_source;
  // --- sink fields (src/sinks; meaningful for ParticleType::Sink only) ---
  std::vector<double> accretion_radius;  //!< sink accretion radius [L]
  //! Sink spin: angular momentum of the accreted gas about the sink [M L^2/T].
  std::vector<V> spin;
  // --- star fields (src/star_formation) ---
  //! Stars: when they formed, the scale factor a in comoving runs and the
  //! time t otherwise (GADGET's StellarFormationTime); 0 for other types.
  std::vector<double> formation_time;
  //! Stars: their mass at formation [M]. Gas in a run with star formation:
  //! its mass before it formed any star, which sets the mass of each of its
  //! stars, initial_mass / star_formation.generations (0 until the first
  //! star-formation pass; in the snapshots of runs with star formation, so
  //! that a run started from one continues the generations).
  std::vector<double> initial_mass;
  //! Gas: its star-formation rate [Msun/yr] at its last step (0 without star
  //! formation); a star that a whole gas particle became keeps the rate it
  //! formed at (not written: star files have no gas fields).
  std::vector<double> sfr;
  // --- magnetic fields (src/mhd; gas, FieldGroup::Magnetic) ---
  //! Magnetic flux density B in the code's magnetic units: P_mag = |B|^2 /
  //! (2 mu_0) with mu_0 = 1 in code units and 4 pi with [units] (B in Gauss),
  //! its rate of change, and its value after the opening half-kick. Three
  //! components in every dimension: in 1D and 2D the components out of the
  //! run's dimensions are evolved too (1.5D / 2.5D MHD).
  std::vector<Vec3> b_field, db_dt, b_half;
  //! The divergence-cleaning scalar psi / c_h (Tricco, Price & Bate 2016;
  //! in units of B), its rate and its half-kick value.
  std::vector<double> psi, dpsi_dt, psi_half;
  //! div B of the last force pass, in the difference form [B/L].
  std::vector<double> div_b;
  // --- velocities out of the plane (gas of 1D / 2D MHD runs, FieldGroup::OutOfPlane) ---
  //! The velocity components d >= Dim (those below Dim are zero: vel holds
  //! them) [L/T], their acceleration by the magnetic stress [L/T^2], and
  //! their value after the opening half-kick. Snapshots carry them in the
  //! columns d >= Dim of Velocities.
  std::vector<Vec3> vel_out, acc_out, vel_out_half;

  //! Calls f(info, field_vector) for every field, in declaration order. This is
  //! the one list of fields; everything generic over fields goes through it.
  template <class F>
  void for_each_field(F&& f) {
    for_each_field_impl(*this, f);
  }
  template <class F>
  void for_each_field(F&& f) const {
    for_each_field_impl(*this, f);
  }

  //! Number of particles of all types.
  std::size_t size() const { return pos.size(); }
  //! True when gas-only fields are allocated.
  bool has_gas_fields() const { return groups_.has(FieldGroup::Gas); }
  //! The groups whose fields are allocated.
  FieldGroups groups() const { return groups_; }
  //! True when the fields of group g (of field f) are allocated.
  bool holds(FieldGroup g) const { return groups_.has(g); }
  bool holds(const FieldInfo& f) const { return groups_.has(f.group()); }
  //! Number of particles of type t.
  std::size_t count(ParticleType t) const {
    std::size_t n = 0;
    for (auto x : type) n += (x == t);
    return n;
  }

  //! Resizes the store to n particles holding `groups`: their fields get n
  //! entries (new entries unset), every other field none.
  void resize(std::size_t n, FieldGroups groups) {
    groups_ = groups;
    for_each_field([&](const FieldInfo& info, auto& v) {
      if (holds(info))
        v.resize(n);
      else
        clear_and_release(v);
    });
  }
  //! Resizes to n particles, with or without the gas fields; the other groups stay.
  void resize(std::size_t n, bool with_gas) { resize(n, groups_.with(FieldGroup::Gas, with_gas)); }

  //! Makes the store hold exactly `groups`: the fields of groups it gains are
  //! size() zeros, those of groups it loses are released; the rest keep their values.
  void set_groups(FieldGroups groups) {
    const std::size_t n = size();
    const FieldGroups before = groups_;
    groups_ = groups;
    for_each_field([&](const FieldInfo& info, auto& v) {
      using T = typename std::decay_t<decltype(v)>::value_type;
      if (!holds(info))
        clear_and_release(v);
      else if (!before.has(info.group()))
        v.assign(n, zero_value<T>());
    });
  }
  //! Adds group g (its fields zero) or drops it.
  void hold(FieldGroup g, bool on = true) { set_groups(groups_.with(g, on)); }

  //! Reorders every field so that new index k holds old index order[k].
  void permute(std::span<const std::uint32_t> order);

  //! Number of bytes held by the fields (for memory reports).
  std::size_t bytes() const {
    std::size_t b = 0;
    for_each_field([&](const FieldInfo&, const auto& v) {
      b += v.capacity() * sizeof(typename std::decay_t<decltype(v)>::value_type);
    });
    return b;
  }

 private:
  FieldGroups groups_;

  template <class Vec>
  static void clear_and_release(Vec& v) {
    Vec().swap(v);
  }

  template <class Self, class F>
  static void for_each_field_impl(Self& s, F& f) {
    constexpr double D = Dim;
    using FS = FieldScope;
    f(FieldInfo{"pos", "Coordinates", "Particle positions", {1, 0, 0}, FS::All, true}, s.pos);
    f(FieldInfo{"vel",
                "Velocities",
                "Particle velocities",
                {1, 0, -1},
                FS::All,
                true,
                {},
                FieldGroup::Common,
                true},
      s.vel);
    f(FieldInfo{"acc", "Acceleration", "Total acceleration (gravity + hydro)", {1, 0, -2}, FS::All},
      s.acc);
    f(FieldInfo{"acc_grav", "", "Gravitational acceleration", {1, 0, -2}, FS::All}, s.acc_grav);
    f(FieldInfo{"mass", "Masses", "Particle masses", {0, 1, 0}, FS::All, true}, s.mass);
    f(FieldInfo{"potential", "Potential", "Specific gravitational potential", {2, 0, -2}, FS::All},
      s.potential);
    f(FieldInfo{"id", "ParticleIDs", "Unique particle identifiers", {0, 0, 0}, FS::All, true},
      s.id);
    f(FieldInfo{"type", "", "Particle type", {0, 0, 0}, FS::All}, s.type);
    f(FieldInfo{"pos_at_build", "", "Position at the last tree build", {1, 0, 0}, FS::All},
      s.pos_at_build);
    f(FieldInfo{"vel_half", "", "Velocity after the opening half-kick", {1, 0, -1}, FS::All},
      s.vel_half);
    f(FieldInfo{"potential_rate", "", "Rate of change of the potential", {2, 0, -3}, FS::All},
      s.potential_rate);
    f(FieldInfo{"potential_curvature",
                "",
                "Second time derivative of the potential",
                {2, 0, -4},
                FS::All},
      s.potential_curvature);
    f(
        FieldInfo{
            "potential_step", "", "Step over which potential_rate was taken", {0, 0, 1}, FS::All},
        s.potential_step);
    f(FieldInfo{"ti_begin", "", "Start of the current step (integer timeline)", {0, 0, 0}, FS::All},
      s.ti_begin);
    f(FieldInfo{"ti_end", "", "End of the current step (integer timeline)", {0, 0, 0}, FS::All},
      s.ti_end);
    constexpr FieldGroup long_range = FieldGroup::LongRange;
    f(FieldInfo{"acc_long",
                "",
                "Long-range (mesh) acceleration",
                {1, 0, -2},
                FS::All,
                false,
                {},
                long_range},
      s.acc_long);
    f(FieldInfo{"potential_long",
                "",
                "Long-range (mesh) potential",
                {2, 0, -2},
                FS::All,
                false,
                {},
                long_range},
      s.potential_long);
    f(FieldInfo{"drift_since_pm",
                "",
                "Displacement since the last mesh solve",
                {1, 0, 0},
                FS::All,
                false,
                {},
                long_range},
      s.drift_since_pm);
    f(FieldInfo{"force_cost", "", "Interactions of the last force evaluation", {0, 0, 0}, FS::All},
      s.force_cost);
    f(FieldInfo{"h",
                "SmoothingLength",
                "Kernel support radius (W = 0 for r > h)",
                {1, 0, 0},
                FS::GasOnly},
      s.h);
    f(FieldInfo{"rho", "Density", "SPH density", {-D, 1, 0}, FS::GasOnly}, s.rho);
    // A = P / rho^gamma: [P] = M L^(2-D) t^-2 over [rho]^gamma = M^gamma L^(-D gamma).
    const Dimensions per_gamma_of_A{D, -1, 0};
    f(FieldInfo{"entropy",
                "Entropy",
                "Entropic function A in P = A rho^gamma (code units)",
                {2 - D, 1, -2},
                FS::GasOnly,
                false,
                per_gamma_of_A},
      s.entropy);
    f(FieldInfo{"dentropy_dt",
                "",
                "Rate of change of A",
                {2 - D, 1, -3},
                FS::GasOnly,
                false,
                per_gamma_of_A},
      s.dentropy_dt);
    f(FieldInfo{"u", "InternalEnergy", "Specific internal energy", {2, 0, -2}, FS::GasOnly, true},
      s.u);
    f(FieldInfo{"pressure", "Pressure", "Pressure", {2 - D, 1, -2}, FS::GasOnly}, s.pressure);
    f(FieldInfo{"grad_h", "", "Grad-h correction factor f", {0, 0, 0}, FS::GasOnly}, s.grad_h);
    f(FieldInfo{"div_v", "", "Velocity divergence", {0, 0, -1}, FS::GasOnly}, s.div_v);
    f(FieldInfo{"curl_v", "", "Magnitude of the velocity curl", {0, 0, -1}, FS::GasOnly}, s.curl_v);
    f(FieldInfo{"v_sig", "", "Maximum signal velocity", {1, 0, -1}, FS::GasOnly}, s.v_sig);
    f(FieldInfo{"entropy_half",
                "",
                "A after the opening half-kick",
                {2 - D, 1, -2},
                FS::GasOnly,
                false,
                per_gamma_of_A},
      s.entropy_half);
    f(FieldInfo{"dt_neighbours", "", "Smallest step of the neighbours", {0, 0, 1}, FS::GasOnly},
      s.dt_neighbours);
    f(FieldInfo{"dt_wake", "", "Time-step limiter's wake-up time", {0, 0, 1}, FS::GasOnly},
      s.dt_wake);
    f(FieldInfo{"alpha_visc",
                "ViscosityParameters",
                "Artificial viscosity coefficient alpha of the particle",
                {0, 0, 0},
                FS::GasOnly},
      s.alpha_visc);
    f(FieldInfo{"div_v_prev", "", "div v at the last viscosity update", {0, 0, -1}, FS::GasOnly},
      s.div_v_prev);
    f(FieldInfo{"t_div_v_prev", "", "Time of the last viscosity update", {0, 0, 1}, FS::GasOnly},
      s.t_div_v_prev);
    f(
        FieldInfo{
            "visc_limiter", "", "Shear limiter xi of the viscosity switch", {0, 0, 0}, FS::GasOnly},
        s.visc_limiter);
    f(FieldInfo{"alpha_cond",
                "DiffusionParameters",
                "Artificial conduction switch alpha_u (Price 2008)",
                {0, 0, 0},
                FS::GasOnly},
      s.alpha_cond);
    f(FieldInfo{"alpha_cond_source",
                "",
                "Source rate of the conduction switch",
                {0, 0, -1},
                FS::GasOnly},
      s.alpha_cond_source);
    f(FieldInfo{"accretion_radius",
                "AccretionRadius",
                "Sink accretion radius",
                {1, 0, 0},
                FS::SinkOnly},
      s.accretion_radius);
    f(FieldInfo{"spin",
                "AngularMomentum",
                "Sink spin: angular momentum of the accreted gas about the sink",
                {2, 1, -1},
                FS::SinkOnly},
      s.spin);
    f(FieldInfo{"formation_time",
                "StellarFormationTime",
                "When the star formed: the scale factor a in comoving runs, the time t otherwise",
                {0, 0, 1},
                FS::StarOnly},
      s.formation_time);
    f(FieldInfo{"initial_mass",
                "InitialMasses",
                "Stars: mass at formation; gas: mass before its first star (0: none formed yet)",
                {0, 1, 0},
                FS::StarAndFormingGas},
      s.initial_mass);
    f(FieldInfo{"sfr",
                "StarFormationRates",
                "Star-formation rate of the gas particle in Msun/yr (not code units)",
                {0, 0, 0},
                FS::GasOnly},
      s.sfr);
    // [B] = sqrt of a pressure: M^(1/2) L^((2 - D)/2) T^-1 (Gauss with cgs [units]).
    const Dimensions dims_b{(2 - D) / 2, 0.5, -1};
    const Dimensions dims_db{(2 - D) / 2, 0.5, -2};
    constexpr FieldGroup magnetic = FieldGroup::Magnetic;
    auto magnetic_field = [&](std::string_view member, std::string_view dataset,
                              std::string_view description, Dimensions dims, auto& v) {
      f(FieldInfo{member, dataset, description, dims, FS::GasOnly, false, {}, magnetic}, v);
    };
    magnetic_field("b_field", "MagneticFluxDensities",
                   "Magnetic flux density B (Gauss with physical units; code units: mu_0 = 1)",
                   dims_b, s.b_field);
    magnetic_field("db_dt", "", "Rate of change of B", dims_db, s.db_dt);
    magnetic_field("b_half", "", "B after the opening half-kick", dims_b, s.b_half);
    magnetic_field(
        "psi", "DivergenceCleaningField",
        "Divergence-cleaning scalar psi / c_h (Tricco, Price & Bate 2016), in units of B", dims_b,
        s.psi);
    magnetic_field("dpsi_dt", "", "Rate of change of psi / c_h", dims_db, s.dpsi_dt);
    magnetic_field("psi_half", "", "psi / c_h after the opening half-kick", dims_b, s.psi_half);
    magnetic_field("div_b", "MagneticDivergences", "div B of the last force pass",
                   {dims_b.length - 1, dims_b.mass, dims_b.time}, s.div_b);
    auto out_of_plane = [&](std::string_view member, std::string_view description, Dimensions dims,
                            auto& v) {
      f(FieldInfo{member, "", description, dims, FS::GasOnly, false, {}, FieldGroup::OutOfPlane},
        v);
    };
    out_of_plane("vel_out", "Velocity components out of the run's dimensions", {1, 0, -1},
                 s.vel_out);
    out_of_plane("acc_out", "Magnetic acceleration out of the run's dimensions", {1, 0, -2},
                 s.acc_out);
    out_of_plane("vel_out_half", "vel_out after the opening half-kick", {1, 0, -1}, s.vel_out_half);
  }
};

#define VIRIAL_INSTANTIATE(D) extern template class ParticleStore<D>;
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial
