#pragma once
//! The structure and potential of `virial ic disk` (docs/physics.md §13.9):
//! M200, R200 and the Hernquist halo of SDH05 eqs. 1-2, the disc scale
//! length from the spin (Mo, Mao & White 1998 eqs. 28-32 without adiabatic
//! contraction, as SDH05), and the forces of all components: Hernquist
//! halo and bulge exactly, the exponential discs (stars + gas) in the
//! midplane by Freeman's (1970) thin-disc formula plus the stellar layer's
//! thickness (ThicknessCorrection). The discs' vertical fields are in
//! ics/disk_field.hpp (stars) and ics/disk_vertical.hpp (gas).
#include "ics/disk_galaxy.hpp"
#include "ics/hernquist.hpp"

namespace virial::ics {

//! f_c(c) of Mo, Mao & White (1998) eq. 23: the energy of an NFW halo in
//! units of that of a singular isothermal sphere of the same M200, R200.
double nfw_energy_factor(double c);

//! The change of the midplane v_c^2 of an exponential disc (central surface
//! density sigma0, scale length Rd) when it is a sech^2(z / z0) layer rather
//! than infinitely thin: 2 pi G R int S(k) k J1(kR) [I(k) - 1] dk, with S(k)
//! = sigma0 Rd^2 / (1 + k^2 Rd^2)^(3/2) the disc's Hankel transform and I(k)
//! = int sech^2(z/z0) e^(-k|z|) dz / (2 z0) (Binney & Tremaine 2008 eq.
//! 2.185 summed over layers). Negative: a thick disc pulls less. The k
//! quadrature is set up once for radii up to R_max.
class ThicknessCorrection {
 public:
  ThicknessCorrection(double Rd, double z0, double sigma0, double G, double R_max);
  double operator()(double R) const;

 private:
  double G_;
  std::vector<double> k_, weight_;
};

//! Checks the options (InputError naming the option) and derives the structure.
DiskGalaxyStructure disk_structure(const DiskGalaxyOptions& opt);

//! The total potential's derivatives in (R, z) (z >= 0), all components.
class GalaxyPotential {
 public:
  explicit GalaxyPotential(const DiskGalaxyStructure& s);
  //! Circular velocity^2 of the exponential discs (Freeman 1970): 4 pi G
  //! Sigma0 R_d y^2 [I0 K0 - I1 K1](y), y = R / 2 R_d, for stars and gas,
  //! with the stellar layer's thickness (thickness_vc2_change, tabulated)
  //! when the structure has z0 > 0; the gas layer is taken as thin.
  double disk_vc2(double R) const;
  //! R dPhi/dR at (R, z): halo and bulge exactly, the disc's midplane value.
  double vc2(double R, double z) const;
  //! kappa^2 / (4 Omega^2) in the midplane: 1/2 + R dv_c^2/dR / (4 v_c^2).
  double epicycle_ratio(double R) const;
  //! dPhi/dz of the halo and bulge at (R, z): G M z / (r (r + a)^2) each.
  double spherical_vertical_field(double R, double z) const;
  //! The mass within radius r for the halo's and bulge's Jeans equation:
  //! halo + bulge + the disc mass inside the cylinder R < r.
  double spherical_mass_within(double r) const;
  //! Phi(r), spherically averaged (the disc as the enclosed-mass sphere).
  double spherical_potential(double r) const;
  const Hernquist& halo() const { return halo_; }
  const Hernquist& bulge() const { return bulge_; }
  const DiskGalaxyStructure& structure() const { return s_; }

 private:
  DiskGalaxyStructure s_;
  Hernquist halo_, bulge_;
  double disk_sigma0_;             //!< central surface density of stars + gas
  double thick_dR_ = 0;            //!< spacing of thick_dv2_ in R
  std::vector<double> thick_dv2_;  //!< thickness_vc2_change of the stars on [0, disk_cut]
};

}  // namespace virial::ics
