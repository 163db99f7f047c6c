//! The Simulation's hooks into the sink module (src/sinks; docs/physics.md
//! §24): creation and accretion at the end of a step, for the particles whose
//! step ended (Bate, Bonnell & Price 1995), and the sinks' time steps; on
//! several processes through integrate/distributed_sinks.hpp.
#include "core/dims.hpp"
#include "integrate/distributed_sinks.hpp"
#include "integrate/simulation.hpp"
#include "sinks/sink_step.hpp"

namespace virial::integrate {

template <int Dim>
void Simulation<Dim>::sink_pass(std::span<const std::uint8_t> active) {
  if constexpr (Dim == 3) {
    if (!params_.sinks.enabled) return;
    ScopedTimer t(times_.integrate);
    // Isothermal and barotropic gas carry a bookkeeping u (sph/eos.hpp): the
    // creation test takes 3/2 P / rho instead (sinks/sink_physics.hpp).
    // check_run made sure there are gravity and hydro.
    const sinks::Physics g{params_.gravity.G, params_.gravity.softening,
                           hydro_->evolves_entropy() ? sinks::ThermalEnergy::Evolved
                                                     : sinks::ThermalEnergy::FromPressure,
                           hydro_->kernel_gradient()};
    // Several processes: the counts are over all of them, alike on each.
    const sinks::SinkPass r =
        distributed() ? distributed_sink_pass(*comm_, store_, tree_, box_, params_.sinks, g, active)
                      : sinks::form_and_accrete(store_, tree_, box_, params_.sinks, g, active);
    sinks_formed_ += r.formed;
    sink_accretions_ += r.accreted;
    // The store shrank: the tree's particle ranges no longer hold.
    if (r.removed > 0) {
      if (distributed())
        decompose_and_build();
      else
        rebuild_tree();
    }
  } else {
    (void)active;
  }
}

template <int Dim>
void Simulation<Dim>::sink_timesteps(std::span<double> dt) const {
  if constexpr (Dim == 3) {
    if (!params_.sinks.enabled) return;
    const sinks::Physics g{params_.gravity.G, params_.gravity.softening};
    if (distributed())
      distributed_sink_timesteps(*comm_, store_, box_, g, dt);
    else
      sinks::sink_timesteps(store_, sinks::sink_points(store_), box_, g, dt);
  } else {
    (void)dt;
  }
}

#define VIRIAL_INSTANTIATE(Dim)                                            \
  template void Simulation<Dim>::sink_pass(std::span<const std::uint8_t>); \
  template void Simulation<Dim>::sink_timesteps(std::span<double>) const;
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::integrate
