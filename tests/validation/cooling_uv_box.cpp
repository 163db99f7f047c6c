//! The photo-heated intergalactic medium (docs/physics.md §26.4, §27): a
//! cosmological box from `virial ic cosmo` (the cluster example's
//! cosmology: Einstein-de Sitter, h = 0.5, Omega_b = 0.1, sigma8 = 0.9,
//! its mass resolution of 2 Mpc/h per particle spacing) run from z = 49 to
//! z = 3 with primordial cooling. Gas within a factor 2 of the mean density
//! photo-heated by the UV background sits where the balance of
//! photo-heating and adiabatic expansion holds it, near 1e4 K whatever the
//! reionisation history (Hui & Gnedin 1997, MNRAS 292, 27); the Lyman-alpha
//! forest measures T_0 = 1e4 - 1.5e4 K at z ~ 3 (Becker et al. 2011, MNRAS
//! 410, 1096, depending on the slope of T(rho)) and 1.5e4 - 2e4 K (Schaye et
//! al. 2000, MNRAS 318, 817; Rorai et al. 2018, MNRAS 474, 2871: 1.56e4 +-
//! 0.44e4 K at z = 2.55 - 2.95). Without the background the same gas follows
//! the adiabat of the 40 K start (0.3 K at z = 3) to the temperature floor.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "io/hdf5_util.hpp"
#include "run_util.hpp"

namespace virial::validation {
namespace {

//! The temperatures of the gas within a factor 2 of the mean density.
struct MeanDensityGas {
  std::vector<double> temperatures;
  double quantile(double q) {
    std::sort(temperatures.begin(), temperatures.end());
    return temperatures[static_cast<std::size_t>(q * (temperatures.size() - 1))];
  }
};

MeanDensityGas mean_density_gas(const std::string& snapshot) {
  io::h5::Handle f(H5Fopen(snapshot.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  EXPECT_TRUE(f.valid()) << snapshot;
  const std::size_t n = io::h5::dataset_info(f.get(), "PartType0/Density").dims.at(0);
  std::vector<double> rho(n), mass(n), T(n);
  io::h5::read_dataset(f.get(), "PartType0/Density", H5T_NATIVE_DOUBLE, rho.data());
  io::h5::read_dataset(f.get(), "PartType0/Masses", H5T_NATIVE_DOUBLE, mass.data());
  io::h5::read_dataset(f.get(), "PartType0/Temperature", H5T_NATIVE_DOUBLE, T.data());
  io::h5::Handle header(H5Gopen2(f.get(), "Header", H5P_DEFAULT));
  const double L = io::h5::read_attr_doubles(header.get(), "BoxSize").value().at(0);
  double total = 0;
  for (const double m : mass) total += m;
  const double mean = total / (L * L * L);  // comoving, as Density
  MeanDensityGas g;
  for (std::size_t i = 0; i < n; ++i)
    if (rho[i] > 0.5 * mean && rho[i] < 2 * mean) g.temperatures.push_back(T[i]);
  return g;
}

//! `virial ic cosmo` with `grid`^3 particles of each kind in a box of
//! `box_mpc` Mpc/h, run to z = 3 with primordial cooling, the UV background
//! on or off; the gas near mean density at z = 3.
MeanDensityGas run_to_redshift_3(const std::string& name, int grid, double box_mpc, bool uv) {
  const std::string dir = fresh_dir(name);
  // The cluster example's softening, 60 kpc/h at its spacing of 2 Mpc/h (1/33).
  const double softening = 30 * box_mpc / grid;
  EXPECT_EQ(virial("ic cosmo --grid " + std::to_string(grid) + " --box " + std::to_string(box_mpc) +
                   " --z-start 49 --omega-m 1 --omega-lambda 0 --omega-b 0.1 --h 0.5 "
                   "--sigma8 0.9 --seed 1 -o " +
                   dir + "/ic.h5"),
            0);
  std::ofstream(dir + "/params.toml")
      << "[ic]\nfile = \"ic.h5\"\n[time]\nz_end = 3.0\n[output]\ndir = \"" << dir
      << "/out\"\nredshifts = []\n[hydro]\nenabled = true\ngamma = 1.6666667\n"
      << "[gravity]\nsoftening = " << softening << "\nmax_physical_softening = " << softening / 2
      << "\n"
      << "[cosmology]\nenabled = true\nomega_m = 1.0\nomega_lambda = 0.0\nomega_b = 0.1\n"
      << "h = 0.5\n[cooling]\nenabled = true\nfunction = \"primordial\"\nuv_background = "
      << (uv ? "true" : "false") << "\n";
  EXPECT_EQ(virial("run " + dir + "/params.toml --threads 1"), 0);
  MeanDensityGas g = mean_density_gas(dir + "/out/snapshot_0001.h5");
  EXPECT_GT(g.temperatures.size(), std::size_t(grid) * grid * grid / 4) << "gas near mean density";
  return g;
}

//! Prints the box's temperatures near the mean density and checks that their
//! median lies in the photo-heated range of the test below.
void expect_forest_temperature(MeanDensityGas uv, const char* label) {
  const double median = uv.quantile(0.5);
  std::printf(
      "UV background, %s: %zu gas particles within 2 of the mean density, median T = %.4g K "
      "(10-90 %%: %.3g - %.3g K)\n",
      label, uv.temperatures.size(), median, uv.quantile(0.1), uv.quantile(0.9));
  EXPECT_GT(median, 8e3);
  EXPECT_LT(median, 2.5e4);
}

TEST(CoolingUVBox, MeanDensityGasIsPhotoHeatedToTheForestTemperatureAtRedshift3) {
  // 2 x 16^3 in 64 Mpc/h (the cluster example's box at half its
  // resolution: 32^3 takes 3 min, the DISABLED_ test below; 16^3 in 32
  // Mpc/h 2 min, its cooled halos' short steps). Measured (one thread,
  // 14-18 s + 19-24 s on a loaded machine): median T = 1.061e4 K with the
  // background (10-90 %: 8.9e3 - 1.33e4 K; 3809 particles; 32^3: 1.066e4
  // K), 10 K without it (the floor). Bounds 8e3 - 2.5e4 K: the measurements
  // above (about 1e4 - 2e4 K with their errors) widened by a fifth for the
  // spread between methods and the stand-in background; the median is 1.33
  // times the lower bound. Without the background the bound is 1e3 K
  // (margin a factor 100). With photo-heating switched off
  // (photo_heating_rate = 0, photo-ionisation kept) the background's run
  // gives 10 K and fails.
  expect_forest_temperature(run_to_redshift_3("cooling_uv_box", 16, 64, true), "2 x 16^3");
  MeanDensityGas dark = run_to_redshift_3("cooling_uv_box_off", 16, 64, false);
  const double median_dark = dark.quantile(0.5);
  std::printf("no background: median T = %.4g K\n", median_dark);
  EXPECT_LT(median_dark, 1e3);
}

TEST(CoolingUVBox, DISABLED_ClusterExampleResolution32CubedAtRedshift3) {
  // 2 x 32^3 in 64 Mpc/h, the cluster example's ICs and run
  // (scripts/validate-long-tests: 198 s on a loaded core). Measured: median
  // T = 1.066e4 K (10-90 %: 8.2e3 - 1.43e4 K; 24 821 particles); the bounds
  // above (the median is 1.33 times the lower one).
  expect_forest_temperature(run_to_redshift_3("cooling_uv_box_32", 32, 64, true), "2 x 32^3");
}

}  // namespace
}  // namespace virial::validation
