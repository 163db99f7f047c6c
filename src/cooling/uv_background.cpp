#include "cooling/uv_background.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "cooling/uv_background_table.hpp"
#include "core/errors.hpp"

namespace virial::cooling {

UVBackground UVBackground::parse(std::string_view text, std::string_view source) {
  UVBackground table;
  std::istringstream in{std::string(text)};
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    double v[7];
    int n = 0;
    while (n < 7 && fields >> v[n]) ++n;
    std::string rest;
    const auto where = std::string(source) + " line " + std::to_string(line_number) + ": ";
    if (n != 7 || (fields >> rest)) {
      throw InputError(where +
                       "expected 7 numbers (log10(1+z), Gamma_HI, Gamma_HeI, Gamma_HeII, heat_HI, "
                       "heat_HeI, heat_HeII); fix the row or comment it out with '#'");
    }
    for (int k = 1; k < 7; ++k) {
      if (!(v[k] >= 0) || !std::isfinite(v[k])) {
        throw InputError(where + "column " + std::to_string(k + 1) +
                         " is negative or not finite; rates must be >= 0");
      }
    }
    if (!table.log_zp1_.empty() && !(v[0] > table.log_zp1_.back())) {
      throw InputError(where + "log10(1+z) = " + std::to_string(v[0]) +
                       " does not increase from the row before; sort the rows by redshift");
    }
    table.log_zp1_.push_back(v[0]);
    table.rates_.push_back(PhotoRates{v[1], v[2], v[3], v[4], v[5], v[6]});
  }
  if (table.log_zp1_.size() < 2) {
    throw InputError(std::string(source) + ": a UV background table needs at least two rows");
  }
  return table;
}

const UVBackground& UVBackground::published() {
  static const UVBackground table =
      parse(uv_background_table_text(), "data/cooling/uv_background.txt");
  return table;
}

double UVBackground::start_redshift() const {
  return std::pow(10.0, log_zp1_.back()) - 1.0;
}

PhotoRates UVBackground::at(double redshift) const {
  const double x = std::log10(1.0 + std::max(redshift, 0.0));
  if (x > log_zp1_.back()) return PhotoRates{};
  if (x <= log_zp1_.front()) return rates_.front();
  const auto upper = std::upper_bound(log_zp1_.begin(), log_zp1_.end(), x);
  const std::size_t i = std::min<std::size_t>(upper - log_zp1_.begin(), log_zp1_.size() - 1);
  const double w = (x - log_zp1_[i - 1]) / (log_zp1_[i] - log_zp1_[i - 1]);
  const PhotoRates& a = rates_[i - 1];
  const PhotoRates& b = rates_[i];
  // Geometric where both rows are positive (the rates change by factors
  // over the table), linear where one is zero.
  auto mix = [w](double lo, double hi) {
    return lo > 0 && hi > 0 ? lo * std::pow(hi / lo, w) : lo + w * (hi - lo);
  };
  return PhotoRates{mix(a.gamma_HI, b.gamma_HI),     mix(a.gamma_HeI, b.gamma_HeI),
                    mix(a.gamma_HeII, b.gamma_HeII), mix(a.heat_HI, b.heat_HI),
                    mix(a.heat_HeI, b.heat_HeI),     mix(a.heat_HeII, b.heat_HeII)};
}

}  // namespace virial::cooling
