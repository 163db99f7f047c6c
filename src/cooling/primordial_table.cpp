#include "cooling/primordial_table.hpp"

#include <algorithm>
#include <cmath>

namespace virial::cooling {
namespace {

// Values (rates [erg cm^3 s^-1], abundances) at or below this are
// interpolated linearly: their logarithm is not defined (zero without a
// radiation field) or meaningless.
constexpr double kSmallestLogRate = 1e-280;

// Catmull-Rom weights of the nodes at -1, 0, 1, 2 at t in [0, 1): the cubic
// through the two middle nodes with the centred slopes, exact for
// quadratics.
void catmull_rom_weights(double t, double w[4]) {
  const double t2 = t * t, t3 = t2 * t;
  w[0] = 0.5 * (-t3 + 2 * t2 - t);
  w[1] = 0.5 * (3 * t3 - 5 * t2 + 2);
  w[2] = 0.5 * (-3 * t3 + 4 * t2 + t);
  w[3] = 0.5 * (t3 - t2);
}

double mass_density_of(double n_H) {
  return n_H * kProtonMass_cgs / kHydrogenMassFraction;
}

}  // namespace

PrimordialTable::PrimordialTable(const PrimordialExact& exact) : exact_(exact) {
  const double g = exact.gamma();
  log_u_min_ = std::log10(
      energy_of_temperature(kTemperatureMin, g, mean_molecular_weight(Ionisation::Neutral)));
  const double log_u_max = std::log10(
      energy_of_temperature(kTemperatureMax, g, mean_molecular_weight(Ionisation::FullyIonised)));
  columns_ = static_cast<int>(std::ceil((log_u_max - log_u_min_) / kEnergyStep)) + 1;
  rows_ = static_cast<int>(std::lround((kLogDensityMax - kLogDensityMin) / kDensityStep)) + 1;
  nodes_.resize(static_cast<std::size_t>(rows_) * columns_);
  row_ready_ = std::make_unique<std::once_flag[]>(rows_);
}

void PrimordialTable::fill_row(int j) const {
  std::call_once(row_ready_[j], [&] {
    // A copy: its warm start (the last node's mu) is this row's own.
    const PrimordialExact exact = exact_;
    const double n_H = std::pow(10.0, kLogDensityMin + j * kDensityStep);
    const double rho = mass_density_of(n_H);
    for (int i = 0; i < columns_; ++i) {
      const double u = std::pow(10.0, log_u_min_ + i * kEnergyStep);
      const EquilibriumGas g = exact.equilibrium(rho, u);
      Node& n = nodes_[static_cast<std::size_t>(j) * columns_ + i];
      n.mu = mean_molecular_weight(g.state);
      n.e = g.state.e;
      n.HI = g.state.HI;
      n.cooling = atomic_cooling_rate(g.T, g.state);
      n.heating = photo_heating_rate(n_H, exact.photo(), g.state);
      n.log_e = std::log(std::max(n.e, kSmallestLogRate));
      n.log_HI = std::log(std::max(n.HI, kSmallestLogRate));
      n.log_cooling = std::log(std::max(n.cooling, kSmallestLogRate));
      n.log_heating = std::log(std::max(n.heating, kSmallestLogRate));
    }
  });
}

bool PrimordialTable::lookup(double n_H, double u, Gas& out) const {
  if (!(n_H > 0 && u > 0)) return false;
  const double x = (std::log10(n_H) - kLogDensityMin) / kDensityStep;
  const double y = (std::log10(u) - log_u_min_) / kEnergyStep;
  // Four nodes each way: the cell and one on either side.
  if (!(x >= 1 && y >= 1 && x < rows_ - 2 && y < columns_ - 2)) return false;
  const int j = static_cast<int>(x), i = static_cast<int>(y);
  double wx[4], wy[4];
  catmull_rom_weights(x - j, wx);
  catmull_rom_weights(y - i, wy);
  for (int k = -1; k <= 2; ++k) fill_row(j + k);
  auto mix = [&](double Node::*field) {
    double sum = 0;
    for (int a = 0; a < 4; ++a) {
      double row = 0;
      for (int b = 0; b < 4; ++b) row += wy[b] * (node(j - 1 + a, i - 1 + b).*field);
      sum += wx[a] * row;
    }
    return sum;
  };
  auto smallest = [&](double Node::*field) {
    double m = node(j - 1, i - 1).*field;
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) m = std::min(m, node(j - 1 + a, i - 1 + b).*field);
    return m;
  };
  // Where a value vanishes among the nodes, linear in it from the cell's
  // corners (it is then below kSmallestLogRate on one of them).
  const double fx = x - j, fy = y - i;
  auto corners = [&](double Node::*field) {
    return (1 - fx) * ((1 - fy) * (node(j, i).*field) + fy * (node(j, i + 1).*field)) +
           fx * ((1 - fy) * (node(j + 1, i).*field) + fy * (node(j + 1, i + 1).*field));
  };
  auto positive = [&](double Node::*value, double Node::*log_value) {
    return smallest(value) > kSmallestLogRate ? std::exp(mix(log_value)) : corners(value);
  };
  out.mu = mix(&Node::mu);
  out.e = positive(&Node::e, &Node::log_e);
  out.HI = positive(&Node::HI, &Node::log_HI);
  out.T = temperature_of_energy(u, exact_.gamma(), out.mu);
  out.atomic_cooling = positive(&Node::cooling, &Node::log_cooling);
  out.photo_heating = positive(&Node::heating, &Node::log_heating);
  return true;
}

}  // namespace virial::cooling
