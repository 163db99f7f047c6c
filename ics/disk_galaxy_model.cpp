//! Structure and potential of the disc galaxy (ics/disk_galaxy_model.hpp).
#include "ics/disk_galaxy_model.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "core/errors.hpp"

namespace virial::ics {
namespace {

constexpr double kPi = std::numbers::pi;

std::string number(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError("ic disk: " + what);
}

void check_options(const DiskGalaxyOptions& o) {
  require(o.v200 > 0, "--v200 " + number(o.v200) + " must be > 0 (km/s)");
  require(o.concentration > 1,
          "--concentration " + number(o.concentration) + " must be > 1 (R200 / r_s)");
  require(o.hubble > 0, "--h " + number(o.hubble) + " must be > 0");
  require(o.disk_fraction > 0 && o.disk_fraction < 1,
          "--disk-fraction " + number(o.disk_fraction) + " must be in (0, 1)");
  require(o.bulge_fraction >= 0 && o.disk_fraction + o.bulge_fraction < 1,
          "--bulge-fraction " + number(o.bulge_fraction) +
              " must be >= 0 with --disk-fraction + --bulge-fraction < 1");
  require(o.gas_fraction >= 0 && o.gas_fraction < 1,
          "--gas-fraction " + number(o.gas_fraction) + " must be in [0, 1)");
  require(o.disk_spin_fraction >= 0,
          "--disk-spin-fraction " + number(o.disk_spin_fraction) + " must be >= 0 (0: m_d)");
  require(o.scale_length >= 0,
          "--scale-length " + number(o.scale_length) + " must be >= 0 (0: from --spin)");
  require(o.scale_length > 0 || o.spin > 0,
          "--spin " + number(o.spin) + " must be > 0 (or give --scale-length)");
  require(o.disk_height > 0, "--disk-height " + number(o.disk_height) + " must be > 0 (z0 / R_d)");
  require(o.bulge_scale > 0, "--bulge-scale " + number(o.bulge_scale) + " must be > 0 (b / R_d)");
  require(o.radial_dispersion > 0,
          "--radial-dispersion " + number(o.radial_dispersion) + " must be > 0");
  require(o.temperature > 0, "--temperature " + number(o.temperature) + " must be > 0 (K)");
  require(o.mu > 0, "--mu " + number(o.mu) + " must be > 0");
  require(o.gamma > 1, "--gamma " + number(o.gamma) + " must be > 1");
  require(o.n_ngb > 0, "--n-ngb " + number(o.n_ngb) + " must be > 0");
  require(o.halo_cut > 0, "--halo-cut " + number(o.halo_cut) + " must be > 0 (R200)");
  require(o.disk_cut > 1, "--disk-cut " + number(o.disk_cut) + " must be > 1 (R_d)");
  require(o.softening >= 0, "--softening " + number(o.softening) + " must be >= 0 (kpc)");
  require(o.n_halo >= 0 && o.n_disk >= 0 && o.n_gas >= 0 && o.n_bulge >= 0,
          "--n-halo, --n-disk, --n-gas and --n-bulge must be >= 0 (0: a share of --n)");
  require(!(o.n_gas > 0 && o.gas_fraction == 0), "--n-gas is given but --gas-fraction is 0");
  require(!(o.n_bulge > 0 && o.bulge_fraction == 0),
          "--n-bulge is given but --bulge-fraction is 0");
}

//! Integral_0^inf u^2 e^-u v_c(u R_d) du of MMW98 eq. 28 (Simpson's rule to u = 40).
double angular_momentum_integral(const DiskGalaxyStructure& s) {
  const GalaxyPotential pot(s);
  const int n = 4000;
  const double du = 40.0 / n;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double u = i * du;
    const double f = u * u * std::exp(-u) * std::sqrt(pot.vc2(u * s.scale_length, 0));
    sum += f * (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2));
  }
  return sum * du / 3;
}

//! R_d with J_d = j_d J: M_d R_d int u^2 e^-u v_c du = j_d lambda sqrt(2 / f_c)
//! M200 R200 V200 (MMW98 eqs. 28-29, the NFW energy of eq. 23), by damped
//! fixed-point iteration from the flat-curve value (MMW98 eq. 12 with f_c).
void solve_scale_length(DiskGalaxyStructure& s, const DiskGalaxyOptions& o) {
  const double jd = o.disk_spin_fraction > 0 ? o.disk_spin_fraction : o.disk_fraction;
  const double disk_mass = o.disk_fraction * s.m200;
  const double target =
      jd * o.spin * std::sqrt(2 / nfw_energy_factor(o.concentration)) * s.m200 * s.r200 * o.v200;
  s.scale_length = target / (2 * disk_mass * o.v200);
  for (int it = 0; it < 200; ++it) {
    s.bulge_scale = o.bulge_scale * s.scale_length;
    const double next = target / (disk_mass * angular_momentum_integral(s));
    const double step = 0.5 * (next - s.scale_length);
    s.scale_length += step;
    if (std::abs(step) < 1e-10 * s.scale_length) return;
  }
  throw InputError("ic disk: the disc scale length from --spin " + number(o.spin) +
                   " did not converge (give --scale-length instead)");
}

//! int_0^inf sech^2(t) e^(-a t) dt = int_0^inf tanh(u / a) e^-u du
//! (by parts, u = a t), by Simpson's rule on [0, 40].
double sech2_laplace(double a) {
  if (a <= 0) return 1;
  const int n = 800;
  const double du = 40.0 / n;
  double sum = 0;
  for (int i = 1; i <= n; ++i) {
    const double u = i * du;
    sum += std::tanh(u / a) * std::exp(-u) * (i == n ? 1 : (i % 2 ? 4 : 2));
  }
  return sum * du / 3;
}

}  // namespace

ThicknessCorrection::ThicknessCorrection(double Rd, double z0, double sigma0, double G,
                                         double R_max)
    : G_(G) {
  if (!(z0 > 0)) return;
  // I(k) - 1 ~ -1 beyond k ~ 1 / z0, where S(k) k ~ k^-2 and J1 oscillates:
  // k to 12 / z0 leaves < 1e-4 of the change; 10 points per period of
  // J1(k R_max) (Simpson's error ~1e-3 of the oscillating part there).
  const double k_max = 12 / z0, dk = std::min(0.63 / R_max, 0.1 / z0);
  const int n = 2 * static_cast<int>(std::ceil(0.5 * k_max / dk));
  const double h = k_max / n;
  k_.resize(n);
  weight_.resize(n);
  for (int i = 1; i <= n; ++i) {
    const double k = i * h, kr = k * Rd;
    const double S = sigma0 * Rd * Rd / std::pow(1 + kr * kr, 1.5);
    k_[i - 1] = k;
    weight_[i - 1] = S * k * (sech2_laplace(k * z0) - 1) * h / 3 * (i == n ? 1 : (i % 2 ? 4 : 2));
  }
}

double ThicknessCorrection::operator()(double R) const {
  if (!(R > 0)) return 0;
  double sum = 0;
  for (std::size_t i = 0; i < k_.size(); ++i) sum += weight_[i] * std::cyl_bessel_j(1, k_[i] * R);
  return 2 * kPi * G_ * R * sum;
}

double nfw_energy_factor(double c) {
  const double l = std::log(1 + c), m = l - c / (1 + c);
  return c * (0.5 - 0.5 / ((1 + c) * (1 + c)) - l / (1 + c)) / (m * m);
}

DiskGalaxyStructure disk_structure(const DiskGalaxyOptions& o) {
  check_options(o);
  DiskGalaxyStructure s;
  s.G = kDiskGalaxyUnits.gravitational_constant();
  const double H0 = kDiskGalaxyUnits.hubble_100() * o.hubble;
  s.m200 = o.v200 * o.v200 * o.v200 / (10 * s.G * H0);
  s.r200 = o.v200 / (10 * H0);
  const double c = o.concentration;
  s.halo_scale = s.r200 / c * std::sqrt(2 * (std::log(1 + c) - c / (1 + c)));
  s.halo_mass = (1 - o.disk_fraction - o.bulge_fraction) * s.m200;
  s.gas_mass = o.gas_fraction * o.disk_fraction * s.m200;
  s.star_mass = (1 - o.gas_fraction) * o.disk_fraction * s.m200;
  s.bulge_mass = o.bulge_fraction * s.m200;
  s.cut_radius = o.halo_cut * s.r200;
  if (o.scale_length > 0) {
    s.scale_length = o.scale_length;
  } else {
    solve_scale_length(s, o);
  }
  s.bulge_scale = o.bulge_scale * s.scale_length;
  s.scale_height = o.disk_height * s.scale_length;
  s.disk_cut = o.disk_cut * s.scale_length;
  require(s.cut_radius > s.disk_cut,
          "--halo-cut " + number(o.halo_cut) + " R200 = " + number(s.cut_radius) +
              " kpc must exceed the disc's --disk-cut radius " + number(s.disk_cut) + " kpc");
  const double k_over_mp = kBoltzmann_cgs / kProtonMass_cgs;  // [cm^2 s^-2 K^-1]
  const double v = kDiskGalaxyUnits.velocity_in_cm_per_s;
  s.sound_speed2 = k_over_mp * o.temperature / (o.mu * v * v);
  return s;
}

GalaxyPotential::GalaxyPotential(const DiskGalaxyStructure& s)
    : s_(s),
      halo_{s.halo_mass, s.halo_scale},
      bulge_{s.bulge_mass, s.bulge_scale > 0 ? s.bulge_scale : 1},
      disk_sigma0_((s.star_mass + s.gas_mass) / (2 * kPi * s.scale_length * s.scale_length)) {
  if (!(s.scale_height > 0) || !(s.star_mass > 0)) return;
  const int n = 128;
  thick_dR_ = s.disk_cut / n;
  const double sigma0 = s.star_mass / (2 * kPi * s.scale_length * s.scale_length);
  const ThicknessCorrection change(s.scale_length, s.scale_height, sigma0, s.G, s.disk_cut);
  thick_dv2_.resize(n + 1);
  for (int i = 0; i <= n; ++i) thick_dv2_[i] = change(i * thick_dR_);
}

double GalaxyPotential::disk_vc2(double R) const {
  const double Rd = s_.scale_length, y = R / (2 * Rd);
  if (y < 1e-8) return 0;
  if (y > 100) return s_.G * (s_.star_mass + s_.gas_mass) / R;  // I0 K0 - I1 K1 -> 1 / (4 y^3)
  const double b = std::cyl_bessel_i(0, y) * std::cyl_bessel_k(0, y) -
                   std::cyl_bessel_i(1, y) * std::cyl_bessel_k(1, y);
  double thick = 0;
  if (!thick_dv2_.empty()) {
    // Linear in R inside the table; beyond its end the layer is as good as thin.
    const double t = R / thick_dR_;
    const std::size_t i = static_cast<std::size_t>(t);
    if (i + 1 < thick_dv2_.size())
      thick = thick_dv2_[i] + (t - i) * (thick_dv2_[i + 1] - thick_dv2_[i]);
  }
  return 4 * kPi * s_.G * disk_sigma0_ * Rd * y * y * b + thick;
}

double GalaxyPotential::vc2(double R, double z) const {
  const double r = std::hypot(R, z);
  double v2 = disk_vc2(R);
  if (r > 0) {
    for (const Hernquist* h : {&halo_, &bulge_})
      v2 += s_.G * h->mass * R * R / (r * (r + h->scale) * (r + h->scale));
  }
  return v2;
}

double GalaxyPotential::epicycle_ratio(double R) const {
  const double dR = 1e-4 * s_.scale_length;
  if (R < 2 * dR) return 1;  // solid-body rotation at the centre
  const double v2 = vc2(R, 0);
  if (!(v2 > 0)) return 1;
  const double dv2 = (vc2(R + dR, 0) - vc2(R - dR, 0)) / (2 * dR);
  return 0.5 + R * dv2 / (4 * v2);
}

double GalaxyPotential::spherical_vertical_field(double R, double z) const {
  const double r = std::hypot(R, z);
  if (!(r > 0)) return 0;
  double g = 0;
  for (const Hernquist* h : {&halo_, &bulge_})
    g += s_.G * h->mass * z / (r * (r + h->scale) * (r + h->scale));
  return g;
}

double GalaxyPotential::spherical_mass_within(double r) const {
  const double x = r / s_.scale_length;
  return halo_.mass_within(r) + bulge_.mass_within(r) +
         (s_.star_mass + s_.gas_mass) * (1 - (1 + x) * std::exp(-x));
}

double GalaxyPotential::spherical_potential(double r) const {
  const double x = r / s_.scale_length, md = s_.star_mass + s_.gas_mass;
  const double disk = x > 1e-8 ? -s_.G * md * -std::expm1(-x) / r : -s_.G * md / s_.scale_length;
  return halo_.potential(r, s_.G) + bulge_.potential(r, s_.G) + disk;
}

}  // namespace virial::ics
