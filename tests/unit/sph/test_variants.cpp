//! The variant lists give the parameter rows their names, and the factory
//! turns a name into the solver once (or names the key and the choices).
#include <gtest/gtest.h>

#include <string>

#include "core/errors.hpp"
#include "sph/eos.hpp"
#include "sph/forces.hpp"
#include "sph/hydro_solver.hpp"
#include "sph/kernels.hpp"
#include "sph/viscosity.hpp"

namespace virial::sph {
namespace {

std::string choices_of(std::string_view key) {
  const auto* row = find_row<HydroParams>(key);
  EXPECT_NE(row, nullptr) << key;
  return row ? param_range_text(row->info) : "";
}

TEST(Variants, RowsListTheTypeListNames) {
  EXPECT_EQ(choices_of("kernel"), "one of cubic, quintic, wendland-c2, wendland-c4, wendland-c6");
  EXPECT_EQ(choices_of("eos"), "one of adiabatic, isothermal, barotropic");
  EXPECT_EQ(choices_of("viscosity"), "one of cullen-dehnen, balsara, constant");
  HydroParams p;
  p.viscosity = "morris-monaghan";
  try {
    p.validate();
    FAIL() << "an unknown viscosity passed validation";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hydro.viscosity"), std::string::npos) << e.what();
  }
}

TEST(Variants, FactoryResolvesEveryCombinationAndTheDimensionDefault) {
  for (const auto k : Kernels<2>::names)
    for (const auto e : EquationsOfState::names)
      for (const auto v : Viscosities::names) {
        HydroParams p;
        p.kernel = k;
        p.eos = e;
        p.viscosity = v;
        const auto s = make_hydro_solver<2>(p);
        EXPECT_EQ(s->params().kernel, k);
        // n_ngb = 0: the kernel's 2D default (sph/kernels.hpp).
        EXPECT_EQ(s->params().n_ngb, default_n_ngb(2, k)) << k;
      }
  // The defaults per kernel and dimension (docs/parameters.md, hydro.n_ngb).
  EXPECT_EQ(default_n_ngb(2, "cubic"), 20.0);
  EXPECT_EQ(default_n_ngb(3, "wendland-c4"), 200.0);
  EXPECT_EQ(default_n_ngb(2, "wendland-c4"), 100.0);
  EXPECT_EQ(default_n_ngb(1, "wendland-c4"), 10.0);
  EXPECT_THROW(default_n_ngb(3, "no-such-kernel"), InputError);
  HydroParams p;
  p.n_ngb = 33;
  EXPECT_EQ(make_hydro_solver<1>(p)->params().n_ngb, 33.0);
  EXPECT_EQ(make_hydro_solver<1>(HydroParams{})->params().n_ngb, 8.0);  // the quintic spline
  EXPECT_EQ(make_hydro_solver<3>(HydroParams{})->params().n_ngb, 110.0);
  p.n_ngb = 0.5;  // neither 0 (default) nor > 1
  EXPECT_THROW(make_hydro_solver<3>(p), InputError);
}

TEST(Variants, SolverExposesTheChosenTypesProperties) {
  // What the sinks' creation test and the run's |dE/E| report read instead
  // of comparing hydro.eos by name: the EOS type's evolves_entropy and the
  // kernel type's dW/dr. Mutation: a constant evolves_entropy fails.
  HydroParams p;
  for (const char* eos : {"adiabatic", "isothermal", "barotropic"}) {
    p.eos = eos;
    EXPECT_EQ(make_hydro_solver<3>(p)->evolves_entropy(), p.eos == "adiabatic") << eos;
  }
  p.kernel = "wendland-c4";
  EXPECT_EQ(make_hydro_solver<3>(p)->kernel_gradient(), &WendlandC4<3>::dW_dr);
  p.kernel = "cubic";
  EXPECT_EQ(make_hydro_solver<3>(p)->kernel_gradient()(0.3, 1.0), CubicSpline<3>::dW_dr(0.3, 1.0));
}

TEST(Variants, ConstantViscosityIsBalsaraWithUnitSwitchBitForBit) {
  // The constant-alpha pair term is the Balsara one with f = 1 for both
  // particles: the two must agree exactly, and the Balsara switch must damp
  // a pure shear (f -> 0) and keep a pure compression (f -> 1).
  const HydroState a = make_hydro_state<CubicSpline<3>>(0.3, 1.0, 0.5, 1.2, 1.0);
  const HydroState b = make_hydro_state<CubicSpline<3>>(0.25, 1.1, 0.4, 1.1, 1.0);
  const PairTerms c = hydro_pair<CubicSpline<3>>(a, b, 0.2, -0.7, ConstantViscosity{0.8});
  const PairTerms s = hydro_pair<CubicSpline<3>>(a, b, 0.2, -0.7, BalsaraViscosity{0.8});
  EXPECT_EQ(c.s, s.s);
  EXPECT_EQ(c.visc, s.visc);
  EXPECT_LT(c.visc, 0.0);  // approaching pair: Pi dW/dr < 0 heats (dW/dr < 0, Pi > 0)
  const BalsaraViscosity bal{0.8};
  EXPECT_LT(bal.particle_switch(1e-3, 10.0, 1.0, 0.1, 0.0), 1e-3);
  EXPECT_GT(bal.particle_switch(10.0, 1e-3, 1.0, 0.1, 0.0), 0.999);
  EXPECT_EQ(ConstantViscosity{0.8}.particle_switch(1e-3, 10.0, 1.0, 0.1, 0.0), 1.0);
}

}  // namespace
}  // namespace virial::sph
