#pragma once
//! The option table of `virial ic` (app/cmd_ic.cpp): every option declared
//! once, with the member of each problem's options struct it sets.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "ics/alfven_wave.hpp"
#include "ics/boss_bodenheimer.hpp"
#include "ics/brio_wu.hpp"
#include "ics/cosmo/cosmo_ic.hpp"
#include "ics/disk_galaxy.hpp"
#include "ics/evrard.hpp"
#include "ics/field_loop.hpp"
#include "ics/gresho.hpp"
#include "ics/kelvin_helmholtz.hpp"
#include "ics/orszag_tang.hpp"
#include "ics/sedov.hpp"
#include "ics/sod.hpp"
#include "ics/turbulent_sphere.hpp"
#include "ics/uniform.hpp"

namespace virial::app::ic {

// --- the options structs of the problems (ics/ has the gas problems' own) ---

struct UniformCli : ics::UniformOptions {
  int dim = 3;  //!< spatial dimension (selects the generator's Dim)
};
struct SodCli : ics::SodOptions {
  int dim = 3;  //!< spatial dimension: 1 or 3
};
struct FieldLoopCli : ics::FieldLoopOptions {
  int dim = 2;  //!< spatial dimension: 2, or 3 for the slab
};
struct BrioWuCli : ics::BrioWuOptions {
  int dim = 3;  //!< spatial dimension: 1 or 3 (2 is refused with the reason)
};
struct AlfvenWaveCli : ics::AlfvenWaveOptions {
  int dim = 3;  //!< spatial dimension: 1, 2 or 3
};
//! ics::plummer takes its parameters as arguments; these are their defaults.
struct PlummerCli {
  std::size_t n = 10000;
  std::uint64_t seed = 1;
  double G = 1.0;          //!< gravitational constant
  double mass = 1.0;       //!< total mass M [M]
  double scale = 1.0;      //!< scale radius a [L]
  double r_max = 100.0;    //!< truncation radius [a]
  double softening = 0.0;  //!< stored in the header when > 0
};

// --- the option table ---

//! What an option sets in one problem: a member of that problem's options
//! struct O (monostate: the problem does not take the option).
template <class O>
using Member = std::variant<std::monostate, double O::*, bool O::*, int O::*, std::string O::*,
                            std::optional<double> O::*>;

//! The value type T of a pointer to member T O::*.
template <class M>
struct MemberValue;
template <class O, class T>
struct MemberValue<T O::*> {
  using type = T;
};

//! The member an option sets in each problem.
struct Sets {
  Member<UniformCli> uniform = {};
  Member<SodCli> sod = {};
  Member<ics::SedovOptions> sedov = {};
  Member<ics::EvrardOptions> evrard = {};
  Member<PlummerCli> plummer = {};
  Member<ics::cosmo::CosmoOptions> cosmo = {};
  Member<ics::TurbulentSphereOptions> turbulent = {};
  Member<ics::BossBodenheimerOptions> bb = {};
  Member<ics::GreshoOptions> gresho = {};
  Member<ics::KelvinHelmholtzOptions> kh = {};
  Member<ics::DiskGalaxyOptions> disk = {};
  Member<AlfvenWaveCli> alfven_wave = {};
  Member<BrioWuCli> brio_wu = {};
  Member<ics::OrszagTangOptions> orszag_tang = {};
  Member<FieldLoopCli> field_loop = {};
};

//! One option: declared once for every problem that takes it. Its default in
//! a problem is the member's value in that problem's default-constructed
//! options struct; `zero_means` words a default of 0 (e.g. "none").
struct Option {
  std::string_view name;     //!< e.g. "--box"
  std::string_view meaning;  //!< one line for --help
  Sets sets;
  std::string_view zero_means = {};
};

//! Every option of `virial ic` except PROBLEM, -o, --n and --seed, which all
//! problems take.
const std::vector<Option>& options();

}  // namespace virial::app::ic
