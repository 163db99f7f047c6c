#pragma once
//! The Hernquist (1990, ApJ 356, 359) sphere, rho = M a / (2 pi r (r + a)^3),
//! and the isotropic Jeans equation of a spherical tracer in a given
//! potential (docs/physics.md §13.9): what `virial ic disk` builds its dark
//! halo and bulge from.
#include <functional>
#include <vector>

namespace virial::ics {

//! A Hernquist sphere of total mass M and scale radius a.
struct Hernquist {
  double mass = 1;   //!< total mass M (the profile extends to infinity)
  double scale = 1;  //!< scale radius a

  //! rho(r) = M a / (2 pi r (r + a)^3).
  double density(double r) const;
  //! M(<r) = M r^2 / (r + a)^2.
  double mass_within(double r) const;
  //! Phi(r) = -G M / (r + a).
  double potential(double r, double G) const;
  //! The radius enclosing the fraction q in (0, 1) of the total mass:
  //! r = a sqrt(q) / (1 - sqrt(q)).
  double radius_of_mass_fraction(double q) const;
  //! The isotropic velocity dispersion of the sphere in its own potential,
  //! Hernquist (1990) eq. 10: sigma_r^2 = (G M / 12 a) [12 r (r + a)^3 / a^4
  //! ln((r + a) / r) - r / (r + a) (25 + 52 r/a + 42 (r/a)^2 + 12 (r/a)^3)].
  double isotropic_dispersion2(double r, double G) const;
};

//! sigma_r^2(r) of an isotropic spherical tracer of density `rho` in the
//! potential of the enclosed mass `mass_within` (all components), zero
//! at the truncation radius r_max: sigma^2 = (1 / rho) int_r^r_max rho G
//! M(<r') / r'^2 dr' (Binney & Tremaine 2008 eq. 4.216 with beta = 0), on a
//! logarithmic grid of `n` radii from r_min to r_max.
class JeansDispersion {
 public:
  JeansDispersion(const std::function<double(double)>& rho,
                  const std::function<double(double)>& mass_within, double G, double r_min,
                  double r_max, int n = 2000);
  //! sigma_r^2 at r (linear in ln r between grid points; the first grid
  //! value below r_min, zero beyond r_max).
  double operator()(double r) const;

 private:
  double ln_min_, dln_;
  std::vector<double> sigma2_;
};

}  // namespace virial::ics
