#pragma once
//! Internal functions shared by the snapshot writer, reader and checkpoints.
#include <array>
#include <string>
#include <type_traits>

#include "core/particle_store.hpp"
#include "io/hdf5_util.hpp"
#include "io/snapshot.hpp"

namespace virial::io::detail {

//! Element type of a store field vector.
template <class V>
using elem_t = typename std::decay_t<V>::value_type;

//! True for vector-valued fields (Vec<Dim>).
template <class T>
inline constexpr bool is_vec_v = !std::is_arithmetic_v<T> && !std::is_enum_v<T>;

//! "PartType<t>".
inline std::string type_group(int t) {
  return "PartType" + std::to_string(t);
}

//! Writes SWIFT's unit attributes and the description to a dataset: units
//! from meta.units, meta.gamma the gas's adiabatic index (the units of A = P
//! / rho^gamma depend on it), the a- and h-scale exponents of a cosmological
//! file at a = meta.time (scale_exponents).
void write_unit_attrs(hid_t dset, const FieldInfo& info, const SnapshotMeta& meta);

//! Unit exponents as text, e.g. "L^1 M^0 t^-1".
std::string units_text(const Dimensions& d);

}  // namespace virial::io::detail

namespace virial::io::detail {

//! The field groups a store read from a file with count[t] particles of type
//! t needs: gas fields with gas, sink fields with PartType3 (sinks when they
//! have AccretionRadius), star fields with stars, and with gas, which may carry
//! InitialMasses (a run releases what its physics does not use).
template <class Count>
FieldGroups groups_for_counts(const std::array<Count, 6>& count) {
  return FieldGroups{}
      .with(FieldGroup::Gas, count[0] > 0)
      .with(FieldGroup::Sinks, count[3] > 0)
      .with(FieldGroup::Stars, count[4] > 0 || count[0] > 0);
}

//! Sets every entry of every field to zero (Eigen vectors start uninitialised).
template <int Dim>
void zero_fields(ParticleStore<Dim>& s) {
  s.for_each_field([](const FieldInfo&, auto& v) {
    using T = elem_t<decltype(v)>;
    if constexpr (is_vec_v<T>) {
      for (auto& x : v) x.setZero();
    } else {
      for (auto& x : v) x = T{};
    }
  });
}

}  // namespace virial::io::detail
