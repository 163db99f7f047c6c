#pragma once
//! The vertical field of the exponential sech^2 stellar disc of `virial ic
//! disk` (docs/physics.md §13.9): F_z(R, z) = 2 pi G int S(k) k J0(kR) V(k,
//! z) dk, with S(k) = Sigma0 Rd^2 / (1 + k^2 Rd^2)^(3/2) the disc's Hankel
//! transform and V(k, z) = int zeta(z') sgn(z - z') e^(-k|z - z'|) dz' the
//! layer's profile zeta = sech^2(z / z0) / (2 z0) summed over heights
//! (Binney & Tremaine 2008 eq. 2.185). The plane-parallel value 2 pi G
//! Sigma(R) tanh(z / z0) is its k -> 0 limit; inside R_d, where the disc's own
//! rotation curve rises, the true field is weaker by up to ~25 %
//! (Poisson: dF_z/dz = 4 pi G rho - (1/R) d(v_c^2)/dR).
#include <vector>

namespace virial::ics {

class StellarDiskField {
 public:
  //! Tabulated for 0 <= R <= R_max, 0 <= z <= Z.
  StellarDiskField(double Rd, double z0, double sigma0, double G, double R_max, double Z);
  //! F_z >= 0 (towards the midplane) at (R, |z|).
  double operator()(double R, double z) const;
  //! The plane-parallel field 2 pi G Sigma0 e^(-R/Rd) tanh(|z| / z0).
  double slab(double R, double z) const;

 private:
  double Rd_, z0_, sigma0_, G_, dR_, Z_;
  std::vector<std::vector<double>> ratio_;  //!< F_z / slab on the coarse (R, sqrt(z / Z)) grid
};

}  // namespace virial::ics
