#pragma once
//! The vertical structure and the velocity moments of the discs of `virial ic
//! disk` (docs/physics.md §13.9), tabulated on an (R, z) grid.
//!
//! Gas: isothermal (P = c_s^2 rho, the SDH05 construction without their
//! effective equation of state) in vertical hydrostatic equilibrium,
//! d ln rho / dz = -g_z / c_s^2, solved per radius by iterating the gas's own
//! field, in the halo's and bulge's exact vertical field, the stellar
//! layer's (StellarDiskField, ics/disk_field.hpp) and the gas layer's own
//! plane-parallel field 2 pi G Sigma_gas(-z, z) (the layer is thin: a few
//! 10 pc at 1e4 K against R_d of kpc).
//! Stars: sech^2(z / z0) at the given z0, sigma_z^2 from the vertical Jeans
//! equation in the total field (for an isolated sheet pi G Sigma z0, Springel
//! 2005 / Hernquist 1993), sigma_R^2 = f sigma_z^2, sigma_phi^2 = sigma_R^2
//! kappa^2 / (4 Omega^2) (epicyclic approximation) and the mean rotation
//! from the radial Jeans equation, vbar_phi^2 = v_c^2 + sigma_R^2 -
//! sigma_phi^2 + (R / rho) d(rho sigma_R^2)/dR. Gas rotation: v_phi^2 = v_c^2
//! + (R / rho) dP/dR.
#include <functional>
#include <random>
#include <vector>

#include "ics/disk_galaxy_model.hpp"

namespace virial::ics {

//! One isothermal layer on the grid z (z[0] = 0, increasing) of surface
//! density sigma (both sides) and c_s^2, in the external field g_ext(z) >= 0
//! (towards the midplane) plus its own plane-parallel field 4 pi G int_0^z rho.
//! The self field is under-relaxed (half the new value each iteration) to
//! relative changes < 1e-12.
struct IsothermalLayer {
  std::vector<double> ln_rho;         //!< ln rho(z)
  std::vector<double> mass_fraction;  //!< int_0^z rho / (sigma / 2)
  std::vector<double> self_field;     //!< the layer's own field 2 pi G Sigma(-z, z)
};
IsothermalLayer isothermal_layer(const std::vector<double>& z, double sigma, double c2, double G,
                                 const std::function<double(double)>& g_ext);

//! rho(z) sigma_z^2(z) = int_z^zmax rho g dz' on the grid z (vertical Jeans
//! equation), for the density rho and total field g (towards the midplane).
std::vector<double> vertical_pressure(const std::vector<double>& z, const std::vector<double>& rho,
                                      const std::vector<double>& g);

class DiskTables {
 public:
  //! `radial_dispersion` is f = sigma_R^2 / sigma_z^2.
  DiskTables(const GalaxyPotential& pot, double radial_dispersion);

  //! Star moments at (R, |z|): sigma_z^2, mean v_phi, sigma_phi^2 (sigma_R^2 = f sigma_z^2).
  double star_sigma_z2(double R, double z) const { return at(sigma_z2_, R, z); }
  double star_mean_vphi(double R, double z) const { return at(star_vphi_, R, z); }
  double star_sigma_phi2(double R, double z) const { return at(sigma_phi2_, R, z); }
  //! Gas rotation and density at (R, |z|).
  double gas_vphi(double R, double z) const { return at(gas_vphi_, R, z); }
  double gas_density(double R, double z) const;
  //! A gas height |z| >= 0 at radius R from the hydrostatic profile.
  double sample_gas_height(double R, std::mt19937_64& rng) const;
  //! The upper end of the z grid.
  double z_max() const { return z_.back(); }

 private:
  using Table = std::vector<std::vector<double>>;
  double at(const Table& t, double R, double z) const;
  double dR_;
  std::vector<double> z_;
  Table ln_rho_gas_, gas_fraction_, gas_vphi_, sigma_z2_, star_vphi_, sigma_phi2_;
};

}  // namespace virial::ics
