#pragma once
//! What the run loop does differently in a cosmological run (docs/interface.md
//! "Cosmology"): the IC file's header and mass checked against [cosmology],
//! its velocities converted, the output schedule in ln a, exact scale factors
//! in the snapshot headers, the velocities and accelerations of snapshots in
//! GADGET's conventions, and cosmic time for statistics.txt.
#include <optional>
#include <vector>

#include "cosmology/background.hpp"
#include "driver/run_params.hpp"
#include "io/snapshot.hpp"
#include "parallel/communicator.hpp"

namespace virial::driver {

//! The clock of a run: the integration variable tau (time, or ln a).
struct RunClock {
  std::optional<cosmology::Background> background;  //!< set in cosmological runs
  std::vector<double> output_a;                     //!< scale factors of output.redshifts and z_end
  double a_end = 1;                                 //!< scale factor of time.z_end

  bool cosmological() const { return background.has_value(); }
  //! Scale factor at tau: exactly an output's when tau is its ln a (1 outside cosmology).
  double scale_factor(double tau) const;
  //! Time for statistics.txt: cosmic time since a = 0 in cosmological runs, else tau.
  double time(double tau) const;
  //! The output values of tau after tau_begin (snapshot times as for OutputSchedule's extras).
  std::vector<double> output_taus() const;
};

//! The run's clock from its parameters (resolved [units]).
RunClock make_clock(const RunParams& p);

//! A new cosmological run's checks and conversions of the IC file `ic`
//! (docs/interface.md "Cosmology"): [units] present, header Omega0,
//! OmegaLambda, HubbleParam equal to [cosmology] (when the file has them),
//! Time a scale factor before time.z_end and after every output redshift,
//! the total mass omega_m rho_crit BoxSize^3 within 1 %; the Velocities
//! sqrt(a) dx/dt become p = a^2 dx/dt. Throws InputError naming the file and
//! the keys. Returns ln a of the start. Several processes: `ic` is this
//! process's share, the total mass a sum over `comm` (collective; the
//! errors are alike on every process).
template <int Dim>
double prepare_cosmological_ic(const RunParams& p, const RunClock& clock, io::Loaded<Dim>& ic,
                               const parallel::Communicator& comm);

//! A cosmological run without gravity.softening (gravity on) takes the IC
//! file's header Softening (`virial ic cosmo` writes 1/40 of the mean
//! spacing) and returns the line that says so; throws InputError naming
//! gravity.softening and the file when the file has none either. Returns ""
//! when the key is given, gravity is off or the run is not cosmological.
std::string adopt_ic_softening(RunParams& p, double header_softening);

//! The store in snapshot conventions at scale factor a (GADGET-2's):
//! velocities sqrt(a) dx/dt, and the physical peculiar acceleration g / a^2 +
//! f_sph a^(2 - 3 gamma_c) for gas whose equation of state has the comoving
//! index gamma_c (docs/physics.md §22). Holds the snapshot fields and the
//! types only (the other fields are empty).
template <int Dim>
ParticleStore<Dim> snapshot_store(const ParticleStore<Dim>& s, double a, double gamma_c);

}  // namespace virial::driver
