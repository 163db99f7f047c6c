//! The disc galaxy's particles (ics/disk_galaxy.hpp; docs/physics.md §13.9).
#include "ics/disk_galaxy.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

#include "core/errors.hpp"
#include "ics/disk_galaxy_model.hpp"
#include "ics/disk_vertical.hpp"

namespace virial::ics {
namespace {

constexpr double kPi = std::numbers::pi;

double uniform01(std::mt19937_64& rng) {
  return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53;
}

Vec<3> random_direction(std::mt19937_64& rng) {
  const double z = 2 * uniform01(rng) - 1, ph = 2 * kPi * uniform01(rng);
  const double s = std::sqrt(std::max(0.0, 1 - z * z));
  return Vec<3>(s * std::cos(ph), s * std::sin(ph), z);
}

//! x = R / R_d with 1 - (1 + x) e^-x = q (the exponential disc's enclosed
//! mass fraction), by Newton's method from x = -ln(1 - q) + 1.
double exponential_radius(double q) {
  double x = 1 - std::log1p(-q);
  for (int it = 0; it < 60; ++it) {
    const double f = 1 - (1 + x) * std::exp(-x) - q, df = x * std::exp(-x);
    const double step = f / df;
    x = std::max(0.5 * x, x - step);
    if (std::abs(step) < 1e-14 * x) break;
  }
  return x;
}

//! The mass fraction of an exponential disc inside x = R / R_d.
double exponential_mass_fraction(double x) {
  return 1 - (1 + x) * std::exp(-x);
}

//! The masses the components' particles carry: each profile's mass inside its cut.
std::array<double, 4> component_masses(const DiskGalaxyStructure& s) {
  const Hernquist halo{s.halo_mass, s.halo_scale}, bulge{s.bulge_mass, s.bulge_scale};
  const double disk = exponential_mass_fraction(s.disk_cut / s.scale_length);
  return {s.gas_mass * disk, halo.mass_within(s.cut_radius), s.star_mass * disk,
          s.bulge_mass > 0 ? bulge.mass_within(s.cut_radius) : 0.0};
}

//! Counts per type: the given ones, the others sharing n - (given) in
//! proportion to their mass (so that their particles have equal masses).
std::array<std::size_t, 4> component_counts(const DiskGalaxyOptions& o,
                                            const std::array<double, 4>& mass) {
  const std::array<int, 4> given{o.n_gas, o.n_halo, o.n_disk, o.n_bulge};
  std::array<std::size_t, 4> n{};
  double shared_mass = 0;
  std::size_t given_total = 0, shared = 0;
  for (int t = 0; t < 4; ++t) {
    if (given[t] > 0) {
      n[t] = static_cast<std::size_t>(given[t]);
      given_total += n[t];
    } else if (mass[t] > 0) {
      shared_mass += mass[t];
      ++shared;
    }
  }
  if (shared == 0) return n;
  if (o.n < given_total + shared)
    throw InputError("ic disk: --n " + std::to_string(o.n) + " leaves " +
                     std::to_string(o.n > given_total ? o.n - given_total : 0) +
                     " particles for the " + std::to_string(shared) +
                     " components without --n-halo/--n-disk/--n-gas/--n-bulge (raise --n)");
  const double per_mass = static_cast<double>(o.n - given_total) / shared_mass;
  int largest = -1;
  std::size_t shared_total = 0;
  for (int t = 0; t < 4; ++t)
    if (given[t] == 0 && mass[t] > 0) {
      n[t] = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(mass[t] * per_mass)));
      shared_total += n[t];
      if (largest < 0 || n[t] > n[largest]) largest = t;
    }
  // The rounding remainder goes to the largest share, so that the total is --n.
  n[largest] = n[largest] + (o.n - given_total) - shared_total;
  return n;
}

//! Cartesian velocity of cylindrical components (v_R, v_phi, v_z) at x.
Vec<3> cylindrical_velocity(const Vec<3>& x, double vR, double vphi, double vz) {
  const double R = std::hypot(x[0], x[1]);
  const double c = R > 0 ? x[0] / R : 1, s = R > 0 ? x[1] / R : 0;
  return Vec<3>(vR * c - vphi * s, vR * s + vphi * c, vz);
}

//! A spherical Hernquist component: positions inside the cut, isotropic
//! Gaussian velocities of the Jeans dispersion in the total potential,
//! redrawn above 0.95 v_esc (as GADGET's MakeDiskGalaxy does), in
//! antipodal pairs (x, v), (-x, -v): the component's centre of mass is at
//! the origin with the discs and its momentum is zero, instead of scattering
//! by kpc and km/s with the sampled outer particles (an odd count leaves the
//! last particle unpaired).
void sample_spherical(ParticleStore<3>& st, std::size_t first, std::size_t n, double m,
                      const Hernquist& h, const GalaxyPotential& pot, std::mt19937_64& rng) {
  const DiskGalaxyStructure& s = pot.structure();
  const JeansDispersion sigma2([&](double r) { return h.density(r); },
                               [&](double r) { return pot.spherical_mass_within(r); }, s.G,
                               1e-4 * std::min(h.scale, s.scale_length), s.cut_radius);
  const double q_cut = h.mass_within(s.cut_radius) / h.mass;
  std::normal_distribution<double> gauss;
  for (std::size_t i = first; i < first + n; ++i) {
    st.mass[i] = m;
    if ((i - first) % 2 == 1) {
      st.pos[i] = -st.pos[i - 1];
      st.vel[i] = -st.vel[i - 1];
      continue;
    }
    const double r = h.radius_of_mass_fraction(q_cut * uniform01(rng));
    st.pos[i] = r * random_direction(rng);
    const double sigma = std::sqrt(sigma2(r));
    const double v_max2 = 0.95 * 0.95 * 2 * std::abs(pot.spherical_potential(r));
    Vec<3> v;
    do {
      v = Vec<3>(gauss(rng), gauss(rng), gauss(rng)) * sigma;
    } while (v.squaredNorm() > v_max2);
    st.vel[i] = v;
  }
}

void sample_stellar_disk(ParticleStore<3>& st, std::size_t first, std::size_t n, double m,
                         const DiskGalaxyStructure& s, const DiskTables& tab, double f,
                         std::mt19937_64& rng) {
  const double q_cut = exponential_mass_fraction(s.disk_cut / s.scale_length);
  std::normal_distribution<double> gauss;
  for (std::size_t i = first; i < first + n; ++i) {
    const double R = s.scale_length * exponential_radius(q_cut * uniform01(rng));
    const double z = s.scale_height * std::atanh(2 * uniform01(rng) - 1);  // sech^2
    const double phi = 2 * kPi * uniform01(rng);
    st.pos[i] = Vec<3>(R * std::cos(phi), R * std::sin(phi), z);
    const double sz2 = tab.star_sigma_z2(R, z);
    const double vR = std::sqrt(f * sz2) * gauss(rng), vz = std::sqrt(sz2) * gauss(rng);
    const double vphi =
        tab.star_mean_vphi(R, z) + std::sqrt(tab.star_sigma_phi2(R, z)) * gauss(rng);
    st.vel[i] = cylindrical_velocity(st.pos[i], vR, vphi, vz);
    st.mass[i] = m;
  }
}

void sample_gas_disk(ParticleStore<3>& st, std::size_t first, std::size_t n, double m,
                     const DiskGalaxyStructure& s, const DiskTables& tab, double u,
                     std::mt19937_64& rng) {
  const double q_cut = exponential_mass_fraction(s.disk_cut / s.scale_length);
  for (std::size_t i = first; i < first + n; ++i) {
    const double R = s.scale_length * exponential_radius(q_cut * uniform01(rng));
    const double z = tab.sample_gas_height(R, rng) * (uniform01(rng) < 0.5 ? -1 : 1);
    const double phi = 2 * kPi * uniform01(rng);
    st.pos[i] = Vec<3>(R * std::cos(phi), R * std::sin(phi), z);
    st.vel[i] = cylindrical_velocity(st.pos[i], 0, tab.gas_vphi(R, z), 0);
    st.mass[i] = m;
    st.rho[i] = tab.gas_density(R, z);
    st.u[i] = u;
  }
}

}  // namespace

DiskGalaxyIc disk_galaxy(const DiskGalaxyOptions& o) {
  DiskGalaxyIc out;
  const DiskGalaxyStructure s = disk_structure(o);
  out.structure = s;
  const std::array<double, 4> mass = component_masses(s);
  out.count = component_counts(o, mass);
  std::size_t total = 0;
  for (std::size_t c : out.count) total += c;

  InitialConditions<3>& ic = out.ic;
  ic.box = Box<3>::open();
  ic.softening = o.softening;
  ic.gamma = o.gamma;
  ParticleStore<3>& st = ic.store;
  st.resize(total, out.count[0] > 0);
  for (std::size_t i = 0; i < total; ++i) {
    st.vel[i].setZero();
    st.acc[i].setZero();
    st.acc_grav[i].setZero();
    st.id[i] = i + 1;
  }
  const GalaxyPotential pot(s);
  const DiskTables tables(pot, o.radial_dispersion);
  // One generator per component, so that a component's particles do not
  // depend on the counts of the others.
  std::array<std::size_t, 4> first{};
  for (int t = 1; t < 4; ++t) first[t] = first[t - 1] + out.count[t - 1];
  const auto rng = [&](int t) { return std::mt19937_64(o.seed * 4 + t); };
  const auto m = [&](int t) { return out.count[t] ? mass[t] / out.count[t] : 0.0; };
  for (int t = 0; t < 4; ++t)
    for (std::size_t i = first[t]; i < first[t] + out.count[t]; ++i)
      st.type[i] = t == 0 ? ParticleType::Gas : ParticleType::Collisionless;
  if (out.count[0] > 0) {
    auto r = rng(0);
    const double u = s.sound_speed2 / (o.gamma - 1);  // P = (gamma - 1) rho u = c_s^2 rho
    sample_gas_disk(st, first[0], out.count[0], m(0), s, tables, u, r);
  }
  {
    auto r = rng(1);
    sample_spherical(st, first[1], out.count[1], m(1), pot.halo(), pot, r);
  }
  {
    auto r = rng(2);
    sample_stellar_disk(st, first[2], out.count[2], m(2), s, tables, o.radial_dispersion, r);
  }
  if (out.count[3] > 0) {
    auto r = rng(3);
    sample_spherical(st, first[3], out.count[3], m(3), pot.bulge(), pot, r);
  }
  // No net momentum (the discs' is left: ~0.01 km/s). The positions keep
  // the model's centre at the origin.
  double M = 0;
  Vec<3> p = Vec<3>::Zero();
  for (std::size_t i = 0; i < total; ++i) {
    M += st.mass[i];
    p += st.mass[i] * st.vel[i];
  }
  for (std::size_t i = 0; i < total; ++i) st.vel[i] -= p / M;
  if (out.count[0] > 0) finish_gas_fields(st, o.gamma, o.n_ngb);

  std::ostringstream d;
  d << "disk (Springel, Di Matteo & Hernquist 2005): V200 = " << o.v200
    << " km/s, M200 = " << s.m200 << " Msun, R200 = " << s.r200
    << " kpc; Hernquist halo a = " << s.halo_scale << " kpc (c = " << o.concentration
    << "), N = " << out.count[1] << " x " << m(1) << " Msun to " << s.cut_radius
    << " kpc; stellar disc R_d = " << s.scale_length << " kpc, z0 = " << s.scale_height
    << " kpc, N = " << out.count[2] << " x " << m(2) << " Msun; gas (" << o.temperature
    << " K, isothermal) N = " << out.count[0] << " x " << m(0) << " Msun";
  if (out.count[3] > 0)
    d << "; bulge b = " << s.bulge_scale << " kpc, N = " << out.count[3] << " x " << m(3)
      << " Msun";
  d << "; types 0 gas, 1 halo, 2 disc, 3 bulge; units kpc, Msun, km/s; open boundaries, "
       "softening "
    << o.softening << " kpc, seed " << o.seed;
  ic.description = d.str();
  return out;
}

}  // namespace virial::ics
