//! The parameter table (core/param_table.hpp) and the validate() bodies of the
//! parameter structs, which check every row of their section against it.
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/errors.hpp"
#include "core/param_table.hpp"

namespace virial {

namespace {

using K = ParamKind;

// Range helpers: closed/open lower and upper bounds.
struct R {
  double lo = 0, hi = 0;
  bool has_lo = false, lo_open = false, has_hi = false, hi_open = false;
};
constexpr R any() {
  return {};
}
constexpr R gt(double a) {
  return {a, 0, true, true, false, false};
}
constexpr R ge(double a) {
  return {a, 0, true, false, false, false};
}
constexpr R closed(double a, double b) {
  return {a, b, true, false, true, false};
}
constexpr R open_closed(double a, double b) {
  return {a, b, true, true, true, false};
}

constexpr ParamSpec row(std::string_view sec, std::string_view key, K kind,
                        ParamRef (*ref)(RunParams&), R r, std::string_view choices,
                        std::string_view meaning) {
  return ParamSpec{sec,      key,       kind,     ref,       r.lo,    r.hi,
                   r.has_lo, r.lo_open, r.has_hi, r.hi_open, choices, meaning};
}

#define VIRIAL_REF(member) [](RunParams& p) -> ParamRef { return &p.member; }

// clang-format off
const std::array kTable{
  row("ic", "file", K::String, VIRIAL_REF(ic.file), any(), "",
      "IC file, HDF5 or GADGET format-1/-2 binary; a relative path is relative to the parameter file's folder"),
  row("time", "t_end", K::Double, VIRIAL_REF(time.t_end), ge(0), "", "simulated time to stop at"),
  row("time", "dt_max", K::Double, VIRIAL_REF(time.dt_max), ge(0), "",
      "upper limit on the time step; 0 = no limit beyond the output interval"),
  row("time", "dt_min", K::Double, VIRIAL_REF(time.dt_min), gt(0), "",
      "a step below this aborts the run (something has gone wrong)"),
  row("output", "dir", K::String, VIRIAL_REF(output.dir), any(), "",
      "output directory, relative to the working directory; --out overrides"),
  row("output", "interval", K::Double, VIRIAL_REF(output.interval), gt(0), "",
      "simulated time between snapshots"),
  row("output", "restart_interval", K::Double, VIRIAL_REF(output.restart_interval), gt(0), "",
      "wall-clock seconds between checkpoints in DIR/restart/"),
  row("output", "extra_times", K::DoubleList, VIRIAL_REF(output.extra_times), ge(0), "",
      "additional simulated times at which to write snapshots (e.g. a reference solution's)"),
  row("hydro", "enabled", K::Bool, VIRIAL_REF(hydro.enabled), any(), "", "compute SPH forces on gas"),
  row("hydro", "gamma", K::Double, VIRIAL_REF(hydro.gamma), open_closed(1, 10), "",
      "adiabatic index"),
  row("hydro", "kernel", K::String, VIRIAL_REF(hydro.kernel), any(),
      "cubic|quintic|wendland-c2|wendland-c4|wendland-c6", "SPH kernel"),
  row("hydro", "n_ngb", K::Double, VIRIAL_REF(hydro.n_ngb), open_closed(1, 10000), "",
      "neighbour number of the h constraint (PHYSICS.md)"),
  row("hydro", "alpha", K::Double, VIRIAL_REF(hydro.alpha), closed(0, 10), "",
      "artificial viscosity coefficient"),
  row("hydro", "balsara", K::Bool, VIRIAL_REF(hydro.balsara), any(), "",
      "Balsara (1995) shear switch on the viscosity"),
  row("hydro", "courant", K::Double, VIRIAL_REF(hydro.courant), open_closed(0, 1), "",
      "Courant factor (with the support-radius h)"),
  row("hydro", "eos", K::String, VIRIAL_REF(hydro.eos), any(), "adiabatic|isothermal|barotropic",
      "equation of state"),
  row("hydro", "sound_speed", K::Double, VIRIAL_REF(hydro.sound_speed), gt(0), "",
      "isothermal / barotropic low-density sound speed"),
  row("hydro", "rho_crit", K::Double, VIRIAL_REF(hydro.rho_crit), gt(0), "",
      "barotropic: density where the gas turns adiabatic"),
  row("hydro", "h_tolerance", K::Double, VIRIAL_REF(hydro.h_tolerance), open_closed(0, 0.1), "",
      "relative tolerance of the h iteration"),
  row("hydro", "h_max_iterations", K::Int, VIRIAL_REF(hydro.h_max_iterations), closed(1, 1000), "",
      "Newton/bisection steps of the h iteration before giving up"),
  row("gravity", "enabled", K::Bool, VIRIAL_REF(gravity.enabled), any(), "", "compute self-gravity"),
  row("gravity", "G", K::Double, VIRIAL_REF(gravity.G), gt(0), "",
      "gravitational constant in code units"),
  row("gravity", "softening", K::Double, VIRIAL_REF(gravity.softening), ge(0), "",
      "Plummer-equivalent softening length epsilon (PHYSICS.md)"),
  row("gravity", "theta", K::Double, VIRIAL_REF(gravity.theta), closed(0, 2), "",
      "Barnes-Hut opening angle (geometric opening)"),
  row("gravity", "opening", K::String, VIRIAL_REF(gravity.opening), any(), "geometric|relative",
      "tree opening criterion: geometric (theta) or relative (GADGET)"),
  row("gravity", "relative_tolerance", K::Double, VIRIAL_REF(gravity.relative_tolerance), gt(0), "",
      "GADGET's ErrTolForceAcc alpha for the relative opening criterion"),
  row("gravity", "quadrupole", K::Bool, VIRIAL_REF(gravity.quadrupole), any(), "",
      "monopole + quadrupole moments (false: monopole only)"),
  row("gravity", "eta", K::Double, VIRIAL_REF(gravity.eta), open_closed(0, 1), "",
      "gravity time step dt = sqrt(2 eta eps / |a|)"),
  row("tree", "leaf_size", K::Int, VIRIAL_REF(tree.leaf_size), closed(1, 1024), "",
      "particles per leaf bucket"),
  row("tree", "rebuild_fraction", K::Double, VIRIAL_REF(tree.rebuild_fraction), open_closed(0, 1), "",
      "rebuild the tree once a particle drifted this fraction of its leaf size"),
};
// clang-format on

#undef VIRIAL_REF

std::string format_double(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, res.ptr);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x",
                    static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

template <class T>
T& member(const ParamSpec& s, RunParams& p) {
  return *std::get<T*>(s.ref(p));
}

void validate_section(std::string_view section, const RunParams& p) {
  for (const auto& s : parameter_table())
    if (s.section == section) check_param(s, p);
}

}  // namespace

std::span<const ParamSpec> parameter_table() {
  return kTable;
}

const ParamSpec* find_param(std::string_view section, std::string_view key) {
  for (const auto& s : kTable)
    if (s.section == section && s.key == key) return &s;
  return nullptr;
}

std::string param_value_text(const ParamSpec& s, const RunParams& cp) {
  RunParams p = cp;
  switch (s.kind) {
    case K::Bool:
      return member<bool>(s, p) ? "true" : "false";
    case K::Int:
      return std::to_string(member<int>(s, p));
    case K::Double:
      return format_double(member<double>(s, p));
    case K::String:
      return quote(member<std::string>(s, p));
    case K::DoubleList: {
      std::string out = "[";
      for (double v : member<std::vector<double>>(s, p))
        out += (out.size() > 1 ? ", " : "") + format_double(v);
      return out + "]";
    }
  }
  return {};
}

std::string param_range_text(const ParamSpec& s) {
  switch (s.kind) {
    case K::Bool:
      return "a boolean (true or false)";
    case K::String: {
      if (s.choices.empty()) return "a non-empty string";
      std::string out = "one of ";
      std::string_view c = s.choices;
      while (true) {
        const auto bar = c.find('|');
        out += std::string(c.substr(0, bar));
        if (bar == std::string_view::npos) break;
        out += ", ";
        c.remove_prefix(bar + 1);
      }
      return out;
    }
    case K::DoubleList: {
      ParamSpec e = s;
      e.kind = K::Double;
      const std::string r = param_range_text(e);  // "a number ..."
      return "a list of numbers" + r.substr(std::string("a number").size()) + " (may be empty)";
    }
    case K::Int:
    case K::Double: {
      auto num = [&](double v) {
        return s.kind == K::Int ? std::to_string(static_cast<long long>(v)) : format_double(v);
      };
      std::string out = s.kind == K::Int ? "an integer" : "a number";
      if (s.has_lo && s.has_hi) {
        out += " in " + std::string(s.lo_open ? "(" : "[") + num(s.lo) + ", " + num(s.hi) +
               (s.hi_open ? ")" : "]");
      } else if (s.has_lo) {
        out += (s.lo_open ? " > " : " >= ") + num(s.lo);
      } else if (s.has_hi) {
        out += (s.hi_open ? " < " : " <= ") + num(s.hi);
      }
      return out;
    }
  }
  return {};
}

void check_param(const ParamSpec& s, const RunParams& cp) {
  RunParams p = cp;
  const std::string name = std::string(s.section) + "." + std::string(s.key);
  auto fail = [&] {
    throw InputError("parameter " + name + " = " + param_value_text(s, cp) +
                     " is out of range: it must be " + param_range_text(s));
  };
  switch (s.kind) {
    case K::Bool:
      return;
    case K::String: {
      const std::string& v = member<std::string>(s, p);
      if (s.choices.empty()) {
        if (v.empty()) fail();
        return;
      }
      std::string_view c = s.choices;
      while (true) {
        const auto bar = c.find('|');
        if (c.substr(0, bar) == v) return;
        if (bar == std::string_view::npos) break;
        c.remove_prefix(bar + 1);
      }
      fail();
      return;
    }
    case K::Int:
    case K::Double:
    case K::DoubleList: {
      auto check = [&](double v) {
        if (!std::isfinite(v)) fail();
        if (s.has_lo && (s.lo_open ? !(v > s.lo) : !(v >= s.lo))) fail();
        if (s.has_hi && (s.hi_open ? !(v < s.hi) : !(v <= s.hi))) fail();
      };
      if (s.kind == K::DoubleList) {
        for (double v : member<std::vector<double>>(s, p)) check(v);
      } else {
        check(s.kind == K::Int ? member<int>(s, p) : member<double>(s, p));
      }
      return;
    }
  }
}

std::string parameter_reference_markdown() {
  std::ostringstream o;
  o << "| key | type | default | allowed | meaning |\n";
  o << "|---|---|---|---|---|\n";
  const RunParams defaults;
  std::string_view section;
  for (const auto& s : kTable) {
    if (s.section != section) {
      section = s.section;
      o << "| **[" << section << "]** | | | | |\n";
    }
    const char* type = s.kind == K::Bool         ? "bool"
                       : s.kind == K::Int        ? "integer"
                       : s.kind == K::Double     ? "float"
                       : s.kind == K::DoubleList ? "array of floats"
                                                 : "string";
    std::string escaped;
    for (char c : s.meaning) escaped += c == '|' ? std::string("\\|") : std::string(1, c);
    o << "| `" << s.section << "." << s.key << "` | " << type << " | `"
      << param_value_text(s, defaults) << "` | " << param_range_text(s) << " | " << escaped
      << " |\n";
  }
  return o.str();
}

void IcParams::validate() const {
  RunParams p;
  p.ic = *this;
  validate_section("ic", p);
}

void TimeParams::validate() const {
  RunParams p;
  p.time = *this;
  validate_section("time", p);
  if (dt_max > 0 && dt_min > dt_max)
    throw InputError("parameters time.dt_min = " + format_double(dt_min) + " and time.dt_max = " +
                     format_double(dt_max) + " are inconsistent: dt_min must not exceed dt_max");
}

void OutputParams::validate() const {
  RunParams p;
  p.output = *this;
  validate_section("output", p);
}

void HydroParams::validate() const {
  RunParams p;
  p.hydro = *this;
  validate_section("hydro", p);
}

void GravityParams::validate() const {
  RunParams p;
  p.gravity = *this;
  validate_section("gravity", p);
}

void TreeRunParams::validate() const {
  RunParams p;
  p.tree = *this;
  validate_section("tree", p);
}

void RunParams::validate() const {
  ic.validate();
  time.validate();
  output.validate();
  hydro.validate();
  gravity.validate();
  tree.validate();
}

}  // namespace virial
