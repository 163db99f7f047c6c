#pragma once
//! A uniform ionising UV background: photo-ionisation and photo-heating
//! rates per atom as a function of redshift, log10 of each rate interpolated
//! linearly in log10(1 + z) between the rows of a table in the seven-column TREECOOL
//! layout (docs/physics.md §26.3, docs/notes/cooling_rates.md). The table
//! is data/cooling/uv_background.txt, compiled into the library.
#include <string_view>
#include <vector>

#include "cooling/primordial_rates.hpp"

namespace virial::cooling {

class UVBackground {
 public:
  //! The table compiled in from data/cooling/uv_background.txt (parsed once).
  static const UVBackground& published();

  //! Parses a table: '#' lines are comments, every other non-blank line has
  //! seven numbers, log10(1+z) increasing from row to row, rates >= 0.
  //! Throws InputError naming `source`, the line and the fault.
  static UVBackground parse(std::string_view text, std::string_view source);

  //! The rates at `redshift`: interpolated between the bracketing rows, the
  //! first row's below the table's lowest redshift, zero above
  //! `start_redshift()` (before the background switches on).
  PhotoRates at(double redshift) const;

  //! The highest redshift of the table: the background is zero above it.
  double start_redshift() const;

  //! Number of rows and one row's log10(1 + z) and rates (for checks).
  std::size_t rows() const { return log_zp1_.size(); }
  double row_log10_1pz(std::size_t i) const { return log_zp1_[i]; }
  const PhotoRates& row_rates(std::size_t i) const { return rates_[i]; }

 private:
  std::vector<double> log_zp1_;
  std::vector<PhotoRates> rates_;
};

}  // namespace virial::cooling
