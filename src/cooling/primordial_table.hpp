#pragma once
//! The primordial cooling function at one redshift as a table (docs/physics.md
//! §27.2, docs/notes/cooling.md "Cost"): at nodes equally spaced in log10 n_H
//! and log10 u, the direct evaluation's (PrimordialExact) mu, n_e / n_H,
//! n_HI / n_H, two-body cooling Lambda / n_H^2 and photo-heating
//! Gamma / n_H^2; between them bicubic (Catmull-Rom) interpolation (in mu, in the
//! logarithm of the others: they change by decades across the ionisation
//! of H and He; bilinear in the value where a node's is zero or underflows).
//! Inverse Compton and metal lines are added exactly at the interpolated
//! state. A row of nodes (one density) is evaluated when a look-up first
//! needs it, once, on any thread.
#include <memory>
#include <mutex>
#include <vector>

#include "cooling/primordial_exact.hpp"

namespace virial::cooling {

class PrimordialTable {
 public:
  //! Node spacing [dex] in n_H and in u, and the density range [cm^-3]; the
  //! energy range is that of 8 K neutral to 1e9 K ionised gas: below the
  //! default floor of 10 K, so that gas held there interpolates too (a
  //! look-up needs a node below its cell).
  static constexpr double kDensityStep = 0.1, kEnergyStep = 0.01;
  static constexpr double kLogDensityMin = -8, kLogDensityMax = 4;
  static constexpr double kTemperatureMin = 8, kTemperatureMax = 1e9;

  //! The interpolated gas at one (n_H, u).
  struct Gas {
    double T, mu, e, HI;
    double atomic_cooling;  //!< Lambda / n_H^2 without Compton [erg cm^3 s^-1]
    double photo_heating;   //!< Gamma / n_H^2 [erg cm^3 s^-1]
  };

  explicit PrimordialTable(const PrimordialExact& exact);

  //! The gas at n_H [cm^-3] and u [erg/g]; false outside the table.
  bool lookup(double n_H, double u, Gas& out) const;

  double redshift() const { return exact_.redshift(); }

 private:
  struct Node {
    double mu, e, HI, cooling, heating;
    double log_e, log_HI, log_cooling, log_heating;
  };
  void fill_row(int j) const;
  const Node& node(int j, int i) const {
    return nodes_[static_cast<std::size_t>(j) * columns_ + i];
  }

  PrimordialExact exact_;
  double log_u_min_;
  int rows_, columns_;
  mutable std::vector<Node> nodes_;
  mutable std::unique_ptr<std::once_flag[]> row_ready_;
};

}  // namespace virial::cooling
