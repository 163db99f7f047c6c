#pragma once
//! What the lattice problems in periodic boxes (gresho, orszag-tang,
//! field-loop) share: the checks of their common options, and a periodic box
//! of uniform gas on a cubic lattice carrying a given velocity and magnetic
//! field.
#include <array>
#include <cstddef>
#include <functional>
#include <string>

#include "ics/initial_conditions.hpp"

namespace virial::ics {

//! Throws InputError "<problem>: --n must be at least <min_n> (<layout>)",
//! "--gamma must be > 1" or "--n-ngb must be >= 0 (0 = default)".
void check_lattice_options(const std::string& problem, std::size_t n, std::size_t min_n,
                           const std::string& layout, double gamma, double n_ngb);

//! Gas of density rho and pressure P on the counts[0] x ... lattice of
//! spacing a at the cell centres of the periodic box [0, size) (size =
//! counts a, given exactly), equal masses rho a^Dim, v = velocity(x), B =
//! field(x) (the store holds FieldGroup::Magnetic; in 1D / 2D also
//! OutOfPlane, which takes v's components out of the plane), h for n_ngb
//! (0: default_n_ngb(Dim)); IDs 1..N.
template <int Dim>
InitialConditions<Dim> magnetised_lattice_box(const Vec<Dim>& size,
                                              const std::array<int, Dim>& counts, double spacing,
                                              double rho, double pressure, double gamma,
                                              double n_ngb,
                                              const std::function<Vec3(const Vec<Dim>&)>& velocity,
                                              const std::function<Vec3(const Vec<Dim>&)>& field);

}  // namespace virial::ics
