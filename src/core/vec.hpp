#pragma once
//! Small fixed-size vector types shared by every module (Eigen).
#include <Eigen/Core>
#include <cstdint>

namespace virial {

//! A point or vector in Dim dimensions, in code units.
template <int Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;

//! A vector padded to 3 components, as snapshots store them (unused components 0).
using Vec3 = Eigen::Matrix<double, 3, 1>;

//! Particle types as in GADGET/SWIFT: 0 gas, 1 collisionless (dark matter,
//! an IC file's stellar disc and bulge), 3 sink particles (SWIFT's slot;
//! src/sinks), 4 stars formed from gas (GADGET's PartType4;
//! src/star_formation). Stars are collisionless: everything but the gas
//! passes treats them as type 1.
enum class ParticleType : std::uint8_t { Gas = 0, Collisionless = 1, Sink = 3, Star = 4 };

//! Number of GADGET particle types in a snapshot header.
inline constexpr int kNumGadgetTypes = 6;

//! Pads a Dim-vector to three components with zeros.
template <int Dim>
Vec3 to_vec3(const Vec<Dim>& v) {
  Vec3 out = Vec3::Zero();
  for (int d = 0; d < Dim; ++d) out[d] = v[d];
  return out;
}

//! Takes the first Dim components of a 3-vector.
template <int Dim>
Vec<Dim> from_vec3(const Vec3& v) {
  Vec<Dim> out;
  for (int d = 0; d < Dim; ++d) out[d] = v[d];
  return out;
}

}  // namespace virial
