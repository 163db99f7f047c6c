//! The snapshot datasets of runs with cooling (driver/cooling_fields.hpp).
#include "driver/cooling_fields.hpp"

namespace virial::driver {

std::vector<io::DerivedGasField> cooling_fields(const cooling::CoolingSolver& solver, double a,
                                                std::span<const double> rho,
                                                std::span<const double> u) {
  const std::size_t n = rho.size();
  io::DerivedGasField T{"Temperature", "Gas temperature from the cooling function's state", 1, {}};
  io::DerivedGasField ne{
      "ElectronAbundance", "Free electrons per hydrogen nucleus n_e / n_H", 0, {}};
  io::DerivedGasField hi{
      "NeutralHydrogenAbundance", "Neutral hydrogen per hydrogen nucleus n_HI / n_H", 0, {}};
  T.values.resize(n), ne.values.resize(n), hi.values.resize(n);
  const double z = 1.0 / a - 1.0;
  const double a3 = a * a * a;
  for (std::size_t k = 0; k < n; ++k) {
    const cooling::GasState s = solver.state(rho[k] / a3, u[k], z);
    T.values[k] = s.temperature;
    ne.values[k] = s.electron_abundance;
    hi.values[k] = s.neutral_hydrogen;
  }
  std::vector<io::DerivedGasField> out{std::move(T), std::move(ne), std::move(hi)};
  if (solver.params().metallicity > 0)
    out.push_back({"Metallicity", "Metal mass fraction Z (cooling.metallicity)", 0,
                   std::vector<double>(n, solver.params().metallicity)});
  return out;
}

}  // namespace virial::driver
