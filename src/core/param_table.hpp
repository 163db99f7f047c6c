#pragma once
//! The one table of run parameters: section, key, type, allowed range and
//! meaning of every key of RunParams (defaults are the member initialisers of
//! params.hpp). Used by validate(), by the TOML parser and writer (io/) and to
//! generate docs/parameters.md.
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/params.hpp"

namespace virial {

//! Type of a parameter's value.
enum class ParamKind { Bool, Int, Double, String, DoubleList };

//! Pointer to the member a table row describes, inside one RunParams.
using ParamRef = std::variant<bool*, int*, double*, std::string*, std::vector<double>*>;

//! One row of the parameter table.
struct ParamSpec {
  std::string_view section;
  std::string_view key;
  ParamKind kind;
  ParamRef (*ref)(RunParams&);  //!< the member this row describes
  double lo = 0, hi = 0;  //!< numeric range (lists: of every element; ignored for bool/string)
  bool has_lo = false, lo_open = false, has_hi = false, hi_open = false;
  std::string_view choices;  //!< strings: allowed values separated by '|'; empty = any
  std::string_view meaning;  //!< one line for the docs
};

//! Every parameter key, in documentation order.
std::span<const ParamSpec> parameter_table();
//! The row for "section.key", or nullptr.
const ParamSpec* find_param(std::string_view section, std::string_view key);
//! The value of a row in `p` as a TOML literal (strings quoted, doubles round-trip exactly).
std::string param_value_text(const ParamSpec& s, const RunParams& p);
//! The allowed values of a row in words, e.g. "a number > 0" or "one of cubic, quintic".
std::string param_range_text(const ParamSpec& s);
//! Throws InputError naming "section.key", the value and the allowed range when out of range.
void check_param(const ParamSpec& s, const RunParams& p);
//! The Markdown reference table of all keys (docs/parameters.md is this text).
std::string parameter_reference_markdown();

}  // namespace virial
