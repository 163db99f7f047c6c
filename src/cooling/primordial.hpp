#pragma once
//! Primordial gas in ionisation equilibrium (`cooling.function =
//! "primordial"`; docs/physics.md §26, §27.2): the rates of Katz, Weinberg &
//! Hernquist (1996) with, when cooling.uv_background is on, the
//! photo-ionisation and photo-heating of the UV background at the redshift
//! (none before its start), inverse Compton off the CMB, and metal lines of
//! cooling.metallicity. Rates and states come from tables
//! (cooling/primordial_table.hpp) at the UV background's rows, interpolated
//! in redshift; outside them, and for exact_at, from the direct evaluation
//! (cooling/primordial_exact.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <string_view>
#include <utility>
#include <vector>

#include "cooling/cooling_params.hpp"
#include "cooling/gas_state.hpp"
#include "cooling/primordial_exact.hpp"
#include "cooling/primordial_table.hpp"
#include "cooling/uv_background.hpp"

namespace virial::cooling {

class Primordial {
 public:
  static constexpr std::string_view name = "primordial";

  //! The rates at one redshift: interpolated between the tables of the two
  //! UV-background rows that bracket it (one table without the background)
  //! where they have the gas, else the direct evaluation's.
  class AtRedshift {
   public:
    //! `floor_energy`: the energy at `floor_temperature` when it does not
    //! depend on the density (no photo-ionisation), else NaN.
    AtRedshift(const PrimordialExact& exact, std::shared_ptr<const PrimordialTable> lower,
               std::shared_ptr<const PrimordialTable> upper, double weight,
               double floor_temperature, double floor_energy)
        : exact_(exact),
          lower_(std::move(lower)),
          upper_(std::move(upper)),
          weight_(weight),
          floor_temperature_(floor_temperature),
          floor_energy_(floor_energy) {}
    double temperature(double rho, double u) const {
      PrimordialTable::Gas g;
      return lookup(hydrogen_number_density(rho), u, g) ? g.T : exact_.temperature(rho, u);
    }
    //! The energy of T: one equilibrium, exact. Without photo-ionisation the
    //! equilibrium depends on T alone, so the floor's is computed once.
    double energy(double rho, double T) const {
      if (T == floor_temperature_ && !std::isnan(floor_energy_)) return floor_energy_;
      return exact_.energy(rho, T);
    }
    double net_heating(double rho, double u) const {
      const double n_H = hydrogen_number_density(rho);
      PrimordialTable::Gas g;
      if (!lookup(n_H, u, g)) return exact_.net_heating(rho, u);
      double lambda = g.atomic_cooling - g.photo_heating +
                      g.e * compton_cooling_per_electron(g.T, exact_.redshift()) / n_H;
      if (exact_.metallicity() > 0) lambda += metal_line_cooling_rate(g.T, exact_.metallicity());
      return -n_H * n_H * lambda / rho;
    }
    GasState state(double rho, double u) const {
      PrimordialTable::Gas g;
      if (!lookup(hydrogen_number_density(rho), u, g)) return exact_.state(rho, u);
      return {g.T, g.mu, g.e, g.HI};
    }

   private:
    //! The two tables' gas, weighted linearly in log10(1 + z) as the
    //! background's rates are (geometrically for the positive values).
    bool lookup(double n_H, double u, PrimordialTable::Gas& g) const {
      if (!lower_->lookup(n_H, u, g)) return false;
      PrimordialTable::Gas h;
      if (weight_ == 0 || !upper_->lookup(n_H, u, h)) return weight_ == 0;
      const double w = weight_;
      auto blend = [w](double a, double b) {
        return a > 0 && b > 0 ? a * std::pow(b / a, w) : a + w * (b - a);
      };
      g.mu += w * (h.mu - g.mu);
      g.T = temperature_of_energy(u, exact_.gamma(), g.mu);
      g.e = blend(g.e, h.e);
      g.HI = blend(g.HI, h.HI);
      g.atomic_cooling = blend(g.atomic_cooling, h.atomic_cooling);
      g.photo_heating = blend(g.photo_heating, h.photo_heating);
      return true;
    }

    PrimordialExact exact_;
    std::shared_ptr<const PrimordialTable> lower_, upper_;
    double weight_;
    double floor_temperature_, floor_energy_;
  };

  Primordial(const CoolingParams& p, double gamma)
      : gamma_(gamma),
        uv_(p.uv_background),
        metallicity_(p.metallicity),
        floor_temperature_(p.temperature_floor),
        floor_energy_(PrimordialExact{gamma, p.metallicity, 0.0, PhotoRates{}}.energy(
            1.0, p.temperature_floor)),
        tables_(std::make_shared<Tables>()) {}

  //! The direct evaluation at redshift z (the tables' reference).
  PrimordialExact exact_at(double z) const {
    return {gamma_, metallicity_, z, uv_ ? UVBackground::published().at(z) : PhotoRates{}};
  }

  //! The rates at z. Tables are built on first use: one without the
  //! background (its rates do not depend on z: inverse Compton is added
  //! exactly), one per row of the background's table.
  AtRedshift at(double z) const {
    const UVBackground& uvb = UVBackground::published();
    const double x = std::log10(1.0 + std::max(z, 0.0));
    if (!uv_ || x > uvb.row_log10_1pz(uvb.rows() - 1))
      return {exact_at(z), table_of_row(-1), nullptr, 0.0, floor_temperature_, floor_energy_};
    std::size_t k = 0;
    while (k + 2 < uvb.rows() && uvb.row_log10_1pz(k + 1) <= x) ++k;
    const double x0 = uvb.row_log10_1pz(k), x1 = uvb.row_log10_1pz(k + 1);
    const double w = std::clamp((x - x0) / (x1 - x0), 0.0, 1.0);
    const int row = static_cast<int>(k);
    return {exact_at(z), table_of_row(row),  w > 0 ? table_of_row(row + 1) : nullptr,
            w,           floor_temperature_, std::numeric_limits<double>::quiet_NaN()};
  }

 private:
  struct Tables {
    std::mutex lock;
    //! The latest few, by background row (-1: no background).
    std::vector<std::pair<int, std::shared_ptr<const PrimordialTable>>> kept;
  };
  static constexpr std::size_t kTablesKept = 4;

  std::shared_ptr<const PrimordialTable> table_of_row(int row) const {
    std::lock_guard<std::mutex> hold(tables_->lock);
    auto& kept = tables_->kept;
    for (const auto& [r, t] : kept)
      if (r == row) return t;
    const UVBackground& uvb = UVBackground::published();
    const PrimordialExact exact =
        row < 0
            ? PrimordialExact{gamma_, metallicity_, 0.0, PhotoRates{}}
            : PrimordialExact{gamma_, metallicity_, std::pow(10.0, uvb.row_log10_1pz(row)) - 1.0,
                              uvb.row_rates(static_cast<std::size_t>(row))};
    if (kept.size() >= kTablesKept) kept.erase(kept.begin());
    kept.emplace_back(row, std::make_shared<const PrimordialTable>(exact));
    return kept.back().second;
  }

  double gamma_;
  bool uv_;
  double metallicity_;
  //! The floor and its energy without a radiation field (any density).
  double floor_temperature_, floor_energy_;
  //! Shared by copies; guarded by its lock (at is called from every thread).
  std::shared_ptr<Tables> tables_;
};

}  // namespace virial::cooling
