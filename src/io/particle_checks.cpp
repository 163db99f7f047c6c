//! Validation of loaded particles, generic over the store's field list:
//! finite values, positive masses, non-negative internal energies and
//! smoothing lengths, unique IDs.
#include <algorithm>
#include <cmath>

#include "core/dims.hpp"
#include "core/errors.hpp"
#include "io/snapshot.hpp"
#include "io/snapshot_detail.hpp"

namespace virial::io {

namespace {

// "particle 5 (ID 17, PartType1 index 2)".
template <int Dim>
std::string describe(const ParticleStore<Dim>& s, std::size_t i) {
  std::size_t in_type = 0;
  for (std::size_t k = 0; k < i; ++k) in_type += s.type[k] == s.type[i];
  return "particle " + std::to_string(i) + " (ID " + std::to_string(s.id[i]) + ", PartType" +
         std::to_string(static_cast<int>(s.type[i])) + " index " + std::to_string(in_type) + ")";
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

template <int Dim>
void validate_particles(const ParticleStore<Dim>& s, const std::string& what) {
  const std::size_t n = s.size();
  s.for_each_field([&](const FieldInfo& info, const auto& v) {
    using T = detail::elem_t<decltype(v)>;
    // Only fields that files carry; the others are derived during a run.
    if (v.empty() || info.dataset.empty()) return;
    const std::string name(info.dataset);
    const bool gas_only = info.scope == FieldScope::GasOnly;
    const bool sink_only = info.scope == FieldScope::SinkOnly;
    const bool star_only = info.scope == FieldScope::StarOnly;
    const bool star_or_gas = info.scope == FieldScope::StarAndFormingGas;
    auto applies = [&](std::size_t i) {
      return (!gas_only || s.type[i] == ParticleType::Gas) &&
             (!sink_only || s.type[i] == ParticleType::Sink) &&
             (!star_only || s.type[i] == ParticleType::Star) &&
             (!star_or_gas || s.type[i] == ParticleType::Star || s.type[i] == ParticleType::Gas);
    };
    if constexpr (detail::is_vec_v<T>) {
      std::size_t bad = 0, first = 0;
      for (std::size_t i = 0; i < n; ++i)
        if (!v[i].allFinite() && applies(i) && bad++ == 0) first = i;
      if (bad)
        throw InputError(what + ": " + name + " of " + std::to_string(bad) +
                         " particle(s) are NaN or infinite (first: " + describe(s, first) +
                         "); fix the generator that wrote the file");
    } else if constexpr (std::is_same_v<T, double>) {
      std::size_t bad = 0, first = 0;
      for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(v[i]) && applies(i) && bad++ == 0) first = i;
      if (bad)
        throw InputError(what + ": " + name + " of " + std::to_string(bad) +
                         " particle(s) are NaN or infinite (first: " + describe(s, first) +
                         ", value " + num(v[first]) + "); fix the generator that wrote the file");
      // Sign constraints.
      auto check_sign = [&](bool strict, const char* rule) {
        std::size_t nbad = 0, f = 0;
        for (std::size_t i = 0; i < n; ++i)
          if (applies(i) && (strict ? !(v[i] > 0) : v[i] < 0) && nbad++ == 0) f = i;
        if (nbad)
          throw InputError(what + ": " + name + " of " + std::to_string(nbad) + " particle(s) " +
                           (strict ? "are <= 0" : "are negative") + " (first: " + describe(s, f) +
                           ", value " + num(v[f]) + "); " + rule);
      };
      if (info.member == "mass") check_sign(true, "every mass must be positive");
      if (info.member == "u")
        check_sign(false, "specific internal energies must be >= 0 (0 = cold gas)");
      if (info.member == "h")
        check_sign(false, "smoothing lengths must be >= 0 (0 = no first guess)");
      if (info.member == "rho") check_sign(false, "densities must be >= 0");
    }
  });
  // Unique IDs.
  std::vector<std::pair<std::uint64_t, std::size_t>> ids(n);
  for (std::size_t i = 0; i < n; ++i) ids[i] = {s.id[i], i};
  std::sort(ids.begin(), ids.end());
  for (std::size_t k = 1; k < n; ++k)
    if (ids[k].first == ids[k - 1].first)
      throw InputError(what + ": ParticleIDs are not unique: ID " + std::to_string(ids[k].first) +
                       " is used by " + describe(s, ids[k - 1].second) + " and " +
                       describe(s, ids[k].second) + "; renumber the particles");
}

#define VIRIAL_INSTANTIATE(D) \
  template void validate_particles<D>(const ParticleStore<D>&, const std::string&);
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::io
