#pragma once
//! Whole-record store operations of the distributed passes: concatenating the
//! local particles with received copies and picking rows out of the result.
//! Every field travels (ParticleStore::for_each_field), so a new field needs
//! no change here.
#include <algorithm>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "core/particle_store.hpp"

namespace virial::parallel {

//! Appends every particle of `b` to `a`. A field group that one side lacks
//! is filled with zeros (a store without gas fields gets them when `b` has
//! them).
template <int Dim>
void append_store(ParticleStore<Dim>& a, const ParticleStore<Dim>& b) {
  const std::size_t na = a.size(), nb = b.size();
  a.set_groups(a.groups() | b.groups());  // the gained groups' fields: zeros
  std::vector<const void*> fields;
  b.for_each_field([&](const FieldInfo&, const auto& v) { fields.push_back(&v); });
  std::size_t k = 0;
  a.for_each_field([&](const FieldInfo& info, auto& v) {
    using Vt = std::decay_t<decltype(v)>;
    const Vt& w = *static_cast<const Vt*>(fields[k++]);
    // Not carried (the size test alone cannot tell when `a` is empty).
    if (!a.holds(info)) return;
    if (v.size() != na) return;  // a field this store does not carry
    if (w.size() == nb)
      v.insert(v.end(), w.begin(), w.end());
    else
      v.resize(na + nb, zero_value<typename Vt::value_type>());
  });
}

//! Overwrites row rows[i] of `dst` with particle i of `src`, every field
//! (both with the same field groups).
template <int Dim>
void copy_rows(ParticleStore<Dim>& dst, std::span<const std::uint32_t> rows,
               const ParticleStore<Dim>& src) {
  std::vector<const void*> fields;
  src.for_each_field([&](const FieldInfo&, const auto& v) { fields.push_back(&v); });
  std::size_t k = 0;
  const std::size_t n = dst.size();
  dst.for_each_field([&](const FieldInfo&, auto& v) {
    using Vt = std::decay_t<decltype(v)>;
    const Vt& w = *static_cast<const Vt*>(fields[k++]);
    if (v.size() != n || w.size() != src.size()) return;  // not carried
    for (std::size_t i = 0; i < rows.size(); ++i) v[rows[i]] = w[i];
  });
}

//! The rows idx[0], idx[1], ... of `s`, every field (repetitions allowed).
template <int Dim>
ParticleStore<Dim> select_rows(const ParticleStore<Dim>& s, std::span<const std::uint32_t> idx) {
  ParticleStore<Dim> out;
  out.resize(0, s.groups());
  std::vector<const void*> fields;
  s.for_each_field([&](const FieldInfo&, const auto& v) { fields.push_back(&v); });
  std::size_t k = 0;
  const std::size_t n = s.size();
  out.for_each_field([&](const FieldInfo&, auto& v) {
    using Vt = std::decay_t<decltype(v)>;
    const Vt& w = *static_cast<const Vt*>(fields[k++]);
    if (w.size() != n) return;  // not carried
    v.resize(idx.size());
    for (std::size_t j = 0; j < idx.size(); ++j) v[j] = w[idx[j]];
  });
  return out;
}

}  // namespace virial::parallel
