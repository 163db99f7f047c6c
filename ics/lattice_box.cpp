//! Shared pieces of the periodic lattice problems (ics/lattice_box.hpp).
#include "ics/lattice_box.hpp"

#include <cmath>

#include "core/dims.hpp"
#include "core/errors.hpp"
#include "ics/glass.hpp"
#include "ics/lattice.hpp"

namespace virial::ics {

void check_lattice_options(const std::string& problem, std::size_t n, std::size_t min_n,
                           const std::string& layout, double gamma, double n_ngb) {
  if (n < min_n)
    throw InputError(problem + ": --n must be at least " + std::to_string(min_n) + " (" + layout +
                     ")");
  if (!(gamma > 1)) throw InputError(problem + ": --gamma must be > 1");
  if (!(n_ngb >= 0)) throw InputError(problem + ": --n-ngb must be >= 0 (0 = default)");
}

template <int Dim>
InitialConditions<Dim> magnetised_lattice_box(const Vec<Dim>& size,
                                              const std::array<int, Dim>& counts, double spacing,
                                              double rho, double pressure, double gamma,
                                              double n_ngb,
                                              const std::function<Vec3(const Vec<Dim>&)>& velocity,
                                              const std::function<Vec3(const Vec<Dim>&)>& field) {
  InitialConditions<Dim> ic;
  ic.box = Box<Dim>{true, size};
  ic.gamma = gamma;
  const std::vector<Vec<Dim>> pos = cubic_lattice<Dim>(Vec<Dim>::Zero(), counts, spacing);
  ic.store = make_gas_store<Dim>(pos.size());
  auto& s = ic.store;
  s.hold(FieldGroup::Magnetic);
  if constexpr (Dim < 3) s.hold(FieldGroup::OutOfPlane);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.pos[i] = pos[i];
    const Vec3 v = velocity(pos[i]);
    s.vel[i] = from_vec3<Dim>(v);
    if constexpr (Dim < 3)
      for (int d = Dim; d < 3; ++d) s.vel_out[i][d] = v[d];
    s.b_field[i] = field(pos[i]);
    s.mass[i] = rho * std::pow(spacing, Dim);
    s.rho[i] = rho;
    s.u[i] = pressure / ((gamma - 1) * rho);
  }
  finish_gas_fields(s, gamma, n_ngb > 0 ? n_ngb : default_n_ngb(Dim));
  return ic;
}

#define VIRIAL_INSTANTIATE(D)                                                           \
  template InitialConditions<D> magnetised_lattice_box<D>(                              \
      const Vec<D>&, const std::array<int, D>&, double, double, double, double, double, \
      const std::function<Vec3(const Vec<D>&)>&, const std::function<Vec3(const Vec<D>&)>&);
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::ics
