//! Cosmological runs in the run loop (driver/cosmological_run.hpp).
#include "driver/cosmological_run.hpp"

#include <cmath>
#include <string>

#include "core/dims.hpp"
#include "core/errors.hpp"

namespace virial::driver {
namespace {

bool same(double x, double y, double tol) {
  return std::abs(x - y) <= tol * std::max(1.0, std::abs(y));
}

}  // namespace

double RunClock::scale_factor(double tau) const {
  if (!cosmological()) return 1.0;
  for (double a : output_a)
    if (std::abs(std::log(a) - tau) <= 1e-12) return a;
  return std::exp(tau);
}

double RunClock::time(double tau) const {
  return cosmological() ? background->cosmic_time(scale_factor(tau)) : tau;
}

std::vector<double> RunClock::output_taus() const {
  std::vector<double> out;
  for (double a : output_a) out.push_back(std::log(a));
  return out;
}

RunClock make_clock(const RunParams& p) {
  RunClock c;
  if (!p.cosmology.enabled) return c;
  if (!p.units.given())
    throw InputError(
        "a cosmological run (cosmology.enabled = true) needs physical units: give [units] (e.g. "
        "length_in_cm = 3.085678e21, mass_in_g = 1.989e43, velocity_in_cm_per_s = 1e5 for kpc/h, "
        "1e10 Msun/h, km/s) or an IC file with physical /Units");
  c.background.emplace(p.cosmology, p.units.system().hubble_100());
  c.a_end = 1.0 / (1.0 + p.time.z_end);
  for (double z : p.output.redshifts) c.output_a.push_back(1.0 / (1.0 + z));
  c.output_a.push_back(c.a_end);
  return c;
}

std::string adopt_ic_softening(RunParams& p, double header_softening) {
  if (!p.cosmology.enabled || !p.gravity.enabled || p.was_given("gravity.softening")) return "";
  if (!(header_softening > 0))
    throw InputError(
        "a cosmological run needs gravity.softening: it is not given and the IC file '" +
        p.ic.file +
        "' has no header Softening to adopt; set gravity.softening (comoving, in the "
        "file's length unit; e.g. 1/40 of the mean interparticle spacing BoxSize / N^(1/3))");
  p.gravity.softening = header_softening;
  return "virial: gravity.softening = " + format_double(header_softening) +
         " (comoving) from the IC file's header Softening, as gravity.softening is not given";
}

template <int Dim>
double prepare_cosmological_ic(const RunParams& p, const RunClock& clock, io::Loaded<Dim>& ic,
                               const parallel::Communicator& comm) {
  const std::string what = "IC file '" + p.ic.file + "'";
  const io::SnapshotMeta& m = ic.meta;
  const auto& c = p.cosmology;
  if (m.omega0 > 0) {
    auto check = [&](const char* attr, double file, const char* key, double given) {
      if (!same(file, given, 1e-5))
        throw InputError(what + " has header " + attr + " = " + format_double(file) +
                         " but [cosmology] " + key + " = " + format_double(given) + " (set " + key +
                         " = " + format_double(file) + " or use ICs made for this cosmology)");
    };
    check("Omega0", m.omega0, "omega_m", c.omega_m);
    check("OmegaLambda", m.omega_lambda, "omega_lambda", c.omega_lambda);
    check("HubbleParam", m.hubble_param, "h", c.h);
  }
  const double a0 = m.time;
  if (!(a0 > 0) || a0 > 1.0 + 1e-12)
    throw InputError(
        what + " has header Time = " + format_double(a0) +
        ", which is not a scale factor in (0, 1] (a cosmological IC file's Time is a)");
  if (!(clock.a_end > a0 * (1 + 1e-12)))
    throw InputError("time.z_end = " + format_double(p.time.z_end) + " is not after the start of " +
                     what + " (z = " + format_double(1 / a0 - 1) + "): set time.z_end lower");
  for (double z : p.output.redshifts)
    if (1.0 / (1.0 + z) > clock.a_end * (1 + 1e-12) || 1.0 / (1.0 + z) < a0 * (1 - 1e-12))
      throw InputError("output.redshifts has z = " + format_double(z) +
                       ", outside the run from z = " + format_double(1 / a0 - 1) + " (" + what +
                       ") to time.z_end = " + format_double(p.time.z_end));
  clock.background->check_range(a0, clock.a_end);
  double mass = 0;
  for (double mi : ic.store.mass) mass += mi;
  mass = comm.allreduce(mass, parallel::Op::Sum);
  double volume = 1;
  for (int d = 0; d < Dim; ++d) volume *= ic.box.size[d];
  const double expected = c.omega_m * clock.background->critical_density(p.gravity.G) * volume;
  if (!ic.box.periodic)
    throw InputError(what + " has BoxSize = 0: a cosmological run needs a periodic box");
  if (!(std::abs(mass - expected) <= 0.01 * expected))
    throw InputError(what + ": total mass " + format_double(mass) +
                     " differs from omega_m x rho_crit x BoxSize^3 = " + format_double(expected) +
                     " by more than 1 % (cosmology.omega_m = " + format_double(c.omega_m) +
                     ", G = " + format_double(p.gravity.G) +
                     " from [units]); check omega_m, the units and the box");
  const double s = std::pow(a0, 1.5);  // p = a^2 dx/dt = a^1.5 (sqrt(a) dx/dt)
  for (auto& v : ic.store.vel) v *= s;
  return std::log(a0);
}

template <int Dim>
ParticleStore<Dim> snapshot_store(const ParticleStore<Dim>& s, double a, double gamma_c) {
  // Only the fields that snapshots hold (and the types): the rest of the
  // store is not copied, which keeps an output's memory well under the run's.
  ParticleStore<Dim> out;
  out.resize(0, s.groups());
  std::vector<const void*> fields;
  s.for_each_field([&](const FieldInfo&, const auto& v) { fields.push_back(&v); });
  std::size_t k = 0;
  out.for_each_field([&](const FieldInfo& info, auto& v) {
    const auto& w = *static_cast<const std::decay_t<decltype(v)>*>(fields[k++]);
    if (!info.dataset.empty() || info.member == "type") v = w;
  });
  const double f = 1.0 / std::pow(a, 1.5);
  for (auto& v : out.vel) v *= f;
  const double grav = 1.0 / (a * a), hydro = std::pow(a, 2 - 3 * gamma_c);
  for (std::size_t i = 0; i < out.size(); ++i)
    out.acc[i] = s.acc_grav[i] * grav + (s.acc[i] - s.acc_grav[i]) * hydro;
  return out;
}

#define VIRIAL_INSTANTIATE(Dim)                                                                  \
  template double prepare_cosmological_ic<Dim>(const RunParams&, const RunClock&,                \
                                               io::Loaded<Dim>&, const parallel::Communicator&); \
  template ParticleStore<Dim> snapshot_store<Dim>(const ParticleStore<Dim>&, double, double);
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::driver
