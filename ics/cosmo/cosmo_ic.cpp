//! The cosmological initial conditions generator (docs/physics.md §19).
#include "ics/cosmo/cosmo_ic.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "core/errors.hpp"
#include "core/gadget_units.hpp"
#include "cosmology/background.hpp"
#include "ics/cosmo/fft3d.hpp"
#include "ics/cosmo/gaussian_field.hpp"
#include "ics/cosmo/lpt.hpp"
#include "ics/cosmo/power_spectrum.hpp"
#include "ics/glass.hpp"

namespace virial::ics::cosmo {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGamma = 5.0 / 3.0;  //!< adiabatic index of the gas fields
constexpr double kNgb = 50;           //!< neighbours of the first-guess h

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError("ic cosmo: " + what);
}

//! Side (particles per side) of the glass tile for a grid of n per side: the
//! whole box up to 32, else the largest divisor of n in [8, 32]; 0 if none.
int glass_tile(int n) {
  if (n <= 32) return n;
  for (int m = 32; m >= 8; --m)
    if (n % m == 0) return m;
  return 0;
}

Cosmology cosmology_of(const CosmoOptions& o) {
  Cosmology c;
  c.omega_m = o.omega_m, c.omega_lambda = o.omega_lambda, c.omega_b = o.omega_b, c.h = o.h;
  return c;
}

//! Smallest and largest |k| [h/Mpc] of the modes the field uses: up to
//! (n - 1) / 2 k_f per axis (the Nyquist plane of an even grid is left out).
std::pair<double, double> k_range(const CosmoOptions& o) {
  const double kf = 2.0 * kPi / o.box;
  return {kf, kf * std::sqrt(3.0) * std::max(1, (o.grid - 1) / 2)};
}

PowerSpectrum spectrum_of(const CosmoOptions& o, const Cosmology& c) {
  if (o.power.empty()) {
    PowerSpectrum p = PowerSpectrum::eisenstein_hu(c, o.n_s);
    p.normalise(o.sigma8.value_or(0.8));
    return p;
  }
  PowerSpectrum p = PowerSpectrum::from_file(o.power, "--power");
  const auto [k_lo, k_hi] = k_range(o);
  if (!p.covers(k_lo, k_hi)) {
    std::ostringstream m;
    m << "--power '" << o.power << "': the table covers k = " << p.k_min() << " .. " << p.k_max()
      << " h/Mpc but the box needs " << k_lo << " .. " << k_hi
      << " h/Mpc (extend the table, or change --box or --grid)";
    throw InputError("ic cosmo: " + m.str());
  }
  if (o.sigma8) p.normalise(*o.sigma8);
  return p;
}

//! The glass tile (glass_tile(N)^3 particles of the tile's periodic cube)
//! for --glass; empty otherwise.
std::vector<Vec<3>> glass_tile_points(const CosmoOptions& o, double box) {
  if (!o.glass) return {};
  const int m = glass_tile(o.grid);
  const double side = box / o.grid * m;
  return make_glass<3>(std::size_t(m) * m * m, Box<3>::cubic(side), o.seed).pos;
}

//! Unperturbed positions [kpc/h], shifted by `offset` cells: the grid's
//! points (i + offset) cell, or the glass tile repeated over the box.
std::vector<Vec<3>> unperturbed(const CosmoOptions& o, double box, double offset,
                                const std::vector<Vec<3>>& tile) {
  const int n = o.grid;
  const double cell = box / n;
  std::vector<Vec<3>> q;
  q.reserve(std::size_t(n) * n * n);
  if (!o.glass) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) q.push_back(Vec<3>(i + offset, j + offset, k + offset) * cell);
    return q;
  }
  const int m = glass_tile(n), tiles = n / m;
  const double side = cell * m;
  for (int i = 0; i < tiles; ++i)
    for (int j = 0; j < tiles; ++j)
      for (int k = 0; k < tiles; ++k)
        for (const Vec<3>& p : tile) {
          Vec<3> x = p + Vec<3>(i, j, k) * side + Vec<3>::Constant(offset * cell);
          for (int d = 0; d < 3; ++d) x[d] = x[d] >= box ? x[d] - box : x[d];
          q.push_back(x);
        }
  return q;
}

//! Moves the particles [first, first + q.size()) of s from q by
//! psi1 + c2 psi2 and sets v = vfac (f1 psi1 + f2 c2 psi2). On the grid the
//! fields are evaluated at the particles' points exactly (spectral shift by
//! `offset` cells); on a glass by CIC interpolation. Returns sum |x - q|^2.
double displace(const Lpt& lpt, const CosmoOptions& o, double box, const std::vector<Vec<3>>& q,
                double offset, double c2, double vfac, double f1, double f2, ParticleStore<3>& s,
                std::size_t first) {
  const std::size_t count = q.size();
  std::vector<Vec<3>> disp(count, Vec<3>::Zero());
  for (int d = 0; d < 3; ++d) {
    for (int order = 1; order <= o.lpt; ++order) {
      const double shift = o.glass ? 0.0 : offset;
      const Grid g = order == 1 ? lpt.first_order(d, shift) : lpt.second_order(d, shift);
      const double amp = order == 1 ? 1.0 : c2, rate = order == 1 ? f1 : f2;
#pragma omp parallel for schedule(static)
      for (std::size_t p = 0; p < count; ++p) {
        const std::size_t n = o.grid;
        const double psi = o.glass ? cic_interpolate(g, box, q[p][0], q[p][1], q[p][2])
                                   : g.real(int(p / (n * n)), int(p / n % n), int(p % n));
        disp[p][d] += amp * psi;
        s.vel[first + p][d] += vfac * rate * amp * psi;
      }
    }
  }
  double sum2 = 0.0;
  for (std::size_t p = 0; p < count; ++p) {
    Vec<3> x = q[p] + disp[p];
    for (int d = 0; d < 3; ++d) x[d] -= box * std::floor(x[d] / box);
    for (int d = 0; d < 3; ++d) x[d] = x[d] >= box ? 0.0 : x[d];
    s.pos[first + p] = x;
    sum2 += disp[p].squaredNorm();
  }
  return sum2;
}

}  // namespace

void validate(const CosmoOptions& o) {
  require(o.n == 0, "--n does not apply: the particle count is --grid N (N^3 per type)");
  require(o.grid >= 2 && o.grid <= 1024,
          "--grid " + std::to_string(o.grid) +
              " must be between 2 and 1024 (N^3 particles per type; --grid is required)");
  require(std::isfinite(o.box) && o.box > 0,
          "--box must be a positive box side in Mpc/h (--box is required)");
  require(std::isfinite(o.z_start) && o.z_start >= 0 && o.z_start < 1e4,
          "--z-start must be between 0 and 1e4");
  require(std::isfinite(o.omega_m) && o.omega_m > 0 && o.omega_m <= 10,
          "--omega-m must be in (0, 10]");
  require(std::isfinite(o.omega_lambda) && std::abs(o.omega_lambda) <= 10,
          "--omega-lambda must be a number in [-10, 10]");
  require(std::isfinite(o.omega_b) && o.omega_b >= 0 && o.omega_b < o.omega_m,
          "--omega-b must be >= 0 and below --omega-m (the dark matter needs mass)");
  require(std::isfinite(o.h) && o.h > 0 && o.h <= 10, "--h must be in (0, 10]");
  require(!o.sigma8 || (std::isfinite(*o.sigma8) && *o.sigma8 > 0), "--sigma8 must be > 0");
  require(std::isfinite(o.n_s) && std::abs(o.n_s) < 10, "--n-s must be a number in (-10, 10)");
  require(o.lpt == 1 || o.lpt == 2, "--lpt must be 1 (Zel'dovich) or 2 (second-order LPT)");
  require(!o.glass || glass_tile(o.grid) > 0,
          "--glass needs --grid <= 32 or a --grid with a divisor between 8 and 32 (the glass "
          "tile), e.g. 64, 96, 100 or 128");
  const Cosmology c = cosmology_of(o);
  const double a0 = 1.0 / (1.0 + o.z_start);
  for (int i = 0; i <= 200; ++i) {
    const double a = a0 + (1.0 - a0) * i / 200.0;
    require(c.e2_of_a(a) > 0,
            "--omega-m and --omega-lambda give H^2 <= 0 between --z-start and z = 0 "
            "(a bouncing universe); choose other values");
  }
}

CosmoIc cosmo(const CosmoOptions& o) {
  validate(o);
  CosmoIc out;
  const Cosmology c = cosmology_of(o);
  out.cosmology = c;
  const double a = 1.0 / (1.0 + o.z_start);
  out.a = a;
  const PowerSpectrum p = spectrum_of(o, c);

  const int n = o.grid;
  const std::size_t count = std::size_t(n) * n * n;
  const double box = 1000.0 * o.box;  // kpc/h
  const bool gas = o.omega_b > 0;
  const double d1 = growth_factor(c, a) / growth_factor(c, 1.0);
  const double c2 = second_order_growth(c, a, 1.0);  // D2 / D1^2
  const double f1 = growth_rate(c, a), f2 = second_order_rate(c, a);
  const UnitSystem units = gadget_units();
  const cosmology::Background background(c, units.hubble_100());
  const double vfac = std::sqrt(a) * background.hubble(a);  // km/s per kpc/h, GADGET velocities

  const Fft3d fft(n);
  const Lpt lpt(gaussian_modes(n, o.box, p, d1, o.seed), box, o.lpt == 2, fft);

  ParticleStore<3>& s = out.ic.store;
  const std::size_t total = gas ? 2 * count : count;
  s.resize(total, gas);
  const double rho_crit = background.critical_density(units.gravitational_constant());
  const double volume = box * box * box;
  const double m_gas = o.omega_b * rho_crit * volume / count;
  const double m_dm = (o.omega_m - o.omega_b) * rho_crit * volume / count;
  const double u = internal_energy_of_temperature(gas_temperature(c, a), kGamma);
  const double rho_gas = o.omega_b * rho_crit;  // comoving mean
  for (std::size_t i = 0; i < total; ++i) {
    const bool is_gas = gas && i < count;
    s.pos[i].setZero();
    s.vel[i].setZero();
    s.acc[i].setZero();
    s.acc_grav[i].setZero();
    s.pos_at_build[i].setZero();
    s.type[i] = is_gas ? ParticleType::Gas : ParticleType::Collisionless;
    s.mass[i] = is_gas ? m_gas : m_dm;
    // dark matter 1..N, gas N+1..2N
    s.id[i] = gas ? (i < count ? count + i + 1 : i - count + 1) : i + 1;
    if (is_gas) {
      s.u[i] = u;
      s.rho[i] = rho_gas;
      s.h[i] = support_radius<3>(m_gas, rho_gas, kNgb);
      // A physical (GADGET-2), P the comoving A rho_c^gamma that runs write.
      s.entropy[i] = entropy_from_u(u, rho_gas / (a * a * a), kGamma);
      s.pressure[i] = s.entropy[i] * std::pow(rho_gas, kGamma);
    }
  }
  const std::size_t dm_first = gas ? count : 0;
  const std::vector<Vec<3>> tile = glass_tile_points(o, box);
  const double sum2 =
      displace(lpt, o, box, unperturbed(o, box, 0.5, tile), 0.5, c2, vfac, f1, f2, s, dm_first);
  out.rms_displacement = std::sqrt(sum2 / count);
  if (gas) displace(lpt, o, box, unperturbed(o, box, 0.0, tile), 0.0, c2, vfac, f1, f2, s, 0);

  out.ic.box = Box<3>::cubic(box);
  out.ic.gamma = kGamma;
  out.ic.softening = box / n / 40.0;
  std::ostringstream d;
  d << "cosmo: " << (gas ? "2 x " : "") << n << "^3 particles (dark matter" << (gas ? " + gas" : "")
    << "), box " << o.box << " Mpc/h, z = " << o.z_start << ", Omega_m " << o.omega_m
    << ", Omega_Lambda " << o.omega_lambda << ", Omega_b " << o.omega_b << ", h " << o.h << "; "
    << (o.power.empty() ? "Eisenstein & Hu (1998) no-wiggle spectrum" : "P(k) of " + o.power);
  if (o.power.empty() || o.sigma8) d << ", sigma8 " << p.sigma(8.0);
  d << " at z = 0, D(a)/D(1) = " << d1 << ", " << (o.lpt == 2 ? "2LPT" : "Zel'dovich") << ", "
    << (o.glass ? "glass" : "grid") << " start, seed " << o.seed << "; rms displacement "
    << out.rms_displacement / (box / n) << " cells";
  if (gas) d << "; gas T = " << gas_temperature(c, a) << " K";
  out.ic.description = d.str();
  return out;
}

}  // namespace virial::ics::cosmo
