#pragma once
//! What `virial render` reads from a snapshot: the gas particles (positions,
//! masses, smoothing lengths, densities), the field to show, the box, the
//! header's time and the run's kernel and adiabatic index.
#include <optional>
#include <string>
#include <vector>

#include "core/box.hpp"
#include "core/primordial_gas.hpp"
#include "core/units.hpp"
#include "core/vec.hpp"

namespace virial::render {

//! SPH particles of one snapshot, ready to render: its gas (read_gas), or
//! its stars with smoothing lengths from their neighbours (read_stars).
struct GasInput {
  std::string path;               //!< the snapshot file
  std::string particles = "gas";  //!< what they are, for messages: "gas" or "stars"
  std::vector<Vec<3>> pos;        //!< positions [L] (wrapped into [0, L) when periodic)
  std::vector<double> mass;       //!< masses [M]
  std::vector<double> h;          //!< smoothing lengths = support radii [L], > 0
  std::vector<double> rho;        //!< SPH densities [M/L^3], > 0 (empty for stars)
  std::vector<double> field;      //!< the shown field per particle (empty for density quantities)
  Box<3> box;                     //!< periodic box or open boundaries
  double time = 0;                //!< header Time (the scale factor in cosmological runs)
  double redshift = 0;            //!< header Redshift
  bool cosmological = false;      //!< header HubbleParam > 0 and Omega0 > 0
  double hubble = 0;              //!< header HubbleParam (0 when absent)
  UnitSystem units;               //!< /Units
  std::string kernel = "cubic";   //!< /Parameters hydro:kernel, else cubic
  double gamma = 5.0 / 3.0;       //!< /Parameters hydro:gamma, else 5/3
  std::string field_units;        //!< units text of the field ("" when unknown)
  Dimensions field_dims;          //!< dimensions of the field in code units
  bool field_dims_known = false;  //!< field_dims is meaningful
};

//! The default mean molecular weight of temperatures in K: fully ionised
//! primordial gas, 4 / (3 + 5 X) = 0.588 (core/primordial_gas.hpp). It is
//! the state of the hot gas of halos and shocks that maps show (hydrogen and
//! helium collisionally ionised above ~1e5 K); a run without cooling carries
//! no ionisation state to read, and `--mu 1.22` gives neutral gas instead.
inline constexpr double kDefaultMu = mean_molecular_weight(Ionisation::FullyIonised);

//! Reads the gas of `path` for `quantity` (column-density, density,
//! temperature, or the name of any scalar PartType0 dataset). `kernel` non-empty
//! overrides the file's kernel. Temperatures: without `mu`, the snapshot's
//! PartType0/Temperature when it has one (runs with [cooling]: the
//! temperature of each particle's own ionisation state, docs/physics.md §27);
//! otherwise, with physical /Units, T = (gamma - 1) mu m_p u V^2 / k_B in K
//! (V the velocity unit, mu = kDefaultMu when not given); in code units
//! (gamma - 1) u.
//! Throws InputError (naming the file and the field, and the fix) for a file
//! that is not 3D, has no gas, lacks Density or SmoothingLength, has h <= 0 or
//! rho <= 0, or has no such field.
GasInput read_gas(const std::string& path, const std::string& quantity, const std::string& kernel,
                  std::optional<double> mu);

}  // namespace virial::render
