//! The run's TOML parameter file, driven by the modules' rows (driver/params_file.hpp).
#include "driver/params_file.hpp"

#include <toml++/toml.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "core/errors.hpp"

namespace virial::driver {

namespace {

std::string known_sections(const std::vector<BoundParam>& all) {
  std::string out;
  std::set<std::string_view> seen;
  for (const auto& b : all)
    if (seen.insert(b.section).second) out += (out.empty() ? "" : ", ") + std::string(b.section);
  return out;
}

std::string known_keys(const std::vector<BoundParam>& all, std::string_view section) {
  std::string out;
  for (const auto& b : all)
    if (b.section == section) out += (out.empty() ? "" : ", ") + std::string(b.info->key);
  return out;
}

const BoundParam* find(const std::vector<BoundParam>& all, std::string_view section,
                       std::string_view key) {
  for (const auto& b : all)
    if (b.section == section && b.info->key == key) return &b;
  return nullptr;
}

std::string node_text(const toml::node& n) {
  std::ostringstream o;
  n.visit([&](const auto& x) { o << x; });
  std::string s = o.str();
  if (s.size() > 80) s = s.substr(0, 77) + "...";
  return s;
}

std::string type_word(ParamKind k) {
  switch (k) {
    case ParamKind::Bool:
      return "a boolean (true or false)";
    case ParamKind::Int:
      return "an integer";
    case ParamKind::Double:
      return "a number";
    case ParamKind::String:
      return "a string in quotes";
    case ParamKind::DoubleList:
      return "an array of numbers";
  }
  return {};
}

// Stores node n into the member of b; `where` prefixes messages.
void apply(const BoundParam& b, const toml::node& n, const std::string& where) {
  const std::string name = b.name();
  const ParamInfo& s = *b.info;
  auto wrong = [&] {
    throw InputError(where + ": " + name + " = " + node_text(n) + " has the wrong type: expected " +
                     param_range_text(s));
  };
  const ParamRef ref = b.ref;
  switch (s.kind) {
    case ParamKind::Bool:
      if (!n.is_boolean()) wrong();
      *std::get<bool*>(ref) = n.as_boolean()->get();
      return;
    case ParamKind::Int: {
      if (!n.is_integer()) wrong();
      const std::int64_t v = n.as_integer()->get();
      if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
        throw InputError(where + ": " + name + " = " + std::to_string(v) +
                         " is out of range: it must be " + param_range_text(s));
      *std::get<int*>(ref) = static_cast<int>(v);
      return;
    }
    case ParamKind::Double:
      if (n.is_floating_point())
        *std::get<double*>(ref) = n.as_floating_point()->get();
      else if (n.is_integer())
        *std::get<double*>(ref) = static_cast<double>(n.as_integer()->get());
      else
        wrong();
      return;
    case ParamKind::String:
      if (!n.is_string()) wrong();
      *std::get<std::string*>(ref) = n.as_string()->get();
      return;
    case ParamKind::DoubleList: {
      if (!n.is_array()) wrong();
      std::vector<double> out;
      for (const auto& e : *n.as_array()) {
        if (e.is_floating_point())
          out.push_back(e.as_floating_point()->get());
        else if (e.is_integer())
          out.push_back(static_cast<double>(e.as_integer()->get()));
        else
          wrong();
      }
      *std::get<std::vector<double>*>(ref) = std::move(out);
      return;
    }
  }
}

void check_all(const RunParams& p, const std::string& where) {
  try {
    p.validate();  // every row once, then the cross-key rules
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
}

void apply_override(const std::string& ov, const std::vector<BoundParam>& all,
                    bool& ic_file_overridden, std::vector<std::string>& given) {
  const std::string where = "--set " + ov;
  const auto eq = ov.find('=');
  if (eq == std::string::npos)
    throw InputError(where + ": expected section.key=value (e.g. --set hydro.alpha=1.0)");
  const std::string key = ov.substr(0, eq), value = ov.substr(eq + 1);
  const auto dot = key.find('.');
  if (dot == std::string::npos)
    throw InputError(where + ": '" + key + "' is not of the form section.key (e.g. hydro.alpha)");
  const std::string section = key.substr(0, dot), k = key.substr(dot + 1);
  const BoundParam* s = find(all, section, k);
  if (!s) {
    const std::string keys = known_keys(all, section);
    throw InputError(where + ": unknown parameter " + key +
                     (keys.empty() ? " (known sections: " + known_sections(all) + ")"
                                   : " (keys of [" + section + "]: " + keys + ")"));
  }
  if (section == "ic" && k == "file") ic_file_overridden = true;
  given.push_back(s->name());
  toml::table t;
  bool parsed = true;
  try {
    const std::string doc = "v = " + value;
    t = toml::parse(std::string_view(doc), std::string_view("--set"));
  } catch (const toml::parse_error&) {
    parsed = false;
  }
  if (s->info->kind == ParamKind::String && (!parsed || !t["v"].is_string())) {
    *std::get<std::string*>(s->ref) = value;  // bare strings need no quotes on the command line
    return;
  }
  if (!parsed || !t.contains("v"))
    throw InputError(where + ": value '" + value + "' is not " + type_word(s->info->kind));
  apply(*s, *t.get("v"), where);
}

//! Keys that a run derives or does not use and that are errors to give:
//! gravity.G with [units]; time.t_end and output.interval in cosmological runs.
bool applies(const RunParams& p, const BoundParam& b) {
  const std::string n = b.name();
  if (p.units.given() && n == "gravity.G") return false;
  return !(p.cosmology.enabled && (n == "time.t_end" || n == "output.interval"));
}

std::string not_applicable_reason(const BoundParam& b) {
  return b.name() == "gravity.G"
             ? "Newton's constant in the [units]"
             : "cosmological runs end at time.z_end, snapshots at output.redshifts";
}

}  // namespace

RunParams parse_params_text(const std::string& text, const std::string& origin,
                            const std::string& base_dir,
                            const std::vector<std::string>& overrides) {
  const std::string where = "parameter file '" + origin + "'";
  toml::table tbl;
  try {
    tbl = toml::parse(std::string_view(text), std::string_view(origin));
  } catch (const toml::parse_error& e) {
    throw InputError(where + ", line " + std::to_string(e.source().begin.line) + ", column " +
                     std::to_string(e.source().begin.column) + ": " + std::string(e.description()) +
                     " (not valid TOML)");
  }
  RunParams p;
  const std::vector<BoundParam> all = bind(p);
  for (auto&& [sec, node] : tbl) {
    const std::string section(sec.str());
    const std::string keys = known_keys(all, section);
    if (keys.empty())
      throw InputError(where + ": unknown section [" + section +
                       "] (known sections: " + known_sections(all) + ")");
    if (!node.is_table())
      throw InputError(where + ": '" + section + "' must be a section [" + section +
                       "], not a value");
    for (auto&& [key, val] : *node.as_table()) {
      const std::string k(key.str());
      const BoundParam* s = find(all, section, k);
      if (!s)
        throw InputError(where + ": unknown key " + section + "." + k + " (keys of [" + section +
                         "]: " + keys + ")");
      apply(*s, val, where);
      p.given.push_back(s->name());
    }
  }
  bool ic_overridden = false;
  for (const auto& ov : overrides) apply_override(ov, all, ic_overridden, p.given);
  check_all(p, overrides.empty() ? where : where + " with --set");
  p.resolve_units();
  if (!ic_overridden && !base_dir.empty()) {
    std::filesystem::path f(p.ic.file);
    if (f.is_relative()) f = std::filesystem::path(base_dir) / f;
    p.ic.file = std::filesystem::absolute(f).lexically_normal().string();
  }
  return p;
}

RunParams parse_params(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in)
    throw InputError("cannot open parameter file '" + path +
                     "': no such file or not readable (check the path)");
  std::ostringstream text;
  text << in.rdbuf();
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  const std::string base = parent.empty() ? std::string(".") : parent.string();
  return parse_params_text(text.str(), path, base, overrides);
}

std::string to_toml(const RunParams& cp) {
  RunParams p = cp;
  std::ostringstream o;
  o << "# virial parameters, fully resolved (every key; see docs/parameters.md)\n";
  std::string_view section;
  for (const BoundParam& b : bind(p)) {
    if (b.section != section) {
      section = b.section;
      o << "\n[" << section << "]\n";
    }
    if (!applies(p, b)) {
      o << "# " << b.info->key << " = " << param_value_text(*b.info, b.ref)
        << "  (not given: " << not_applicable_reason(b) << ")\n";
      continue;
    }
    o << b.info->key << " = " << param_value_text(*b.info, b.ref) << "  # " << b.info->meaning
      << "\n";
  }
  return o.str();
}

}  // namespace virial::driver
