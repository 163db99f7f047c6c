#pragma once
//! The integer timeline of individual time steps in power-of-two bins
//! (Springel 2005, MNRAS 364, 1105, sec. 4; SWIFT's timeline; docs/physics.md
//! §18). The run between two output times is one segment of 2^56 ticks; a
//! particle in bin b takes steps of 2^(56 - b) ticks, a power-of-two fraction
//! of the segment, and starts each step at a multiple of its length, so every
//! output time is a time at which all particles are synchronised.
#include <algorithm>
#include <bit>
#include <cstdint>

namespace virial::integrate {

//! A point on the integer timeline of a segment.
using Tick = std::uint64_t;

//! Depth of the deepest bin: steps down to 2^-56 of the segment.
inline constexpr int kMaxBin = 56;
//! Ticks in one segment.
inline constexpr Tick kSegmentTicks = Tick{1} << kMaxBin;

//! One segment [t_begin, t_end] of the run (between two output times).
struct TimeLine {
  double t_begin = 0;  //!< simulated time of tick 0 [T]
  double t_end = 0;    //!< simulated time of tick kSegmentTicks [T]
  //! Length of one tick [T] (t_end - t_begin scaled by a power of two: exact).
  double tick() const { return (t_end - t_begin) / static_cast<double>(kSegmentTicks); }
  //! Simulated time of tick ti; exactly t_end at the end of the segment.
  double time(Tick ti) const {
    return ti >= kSegmentTicks ? t_end : t_begin + static_cast<double>(ti) * tick();
  }
  //! Length of `ticks` ticks [T].
  double span(Tick ticks) const { return static_cast<double>(ticks) * tick(); }
};

//! The longest step (in ticks) that is a power-of-two fraction of the
//! segment, no longer than dt [T], and synchronised at ti (a particle enters a
//! longer bin only at a multiple of its length: GADGET-2's rule). 0 when even
//! one tick is longer than dt.
inline Tick choose_step(double dt, double tick, Tick ti) {
  const double n = dt / tick;
  if (!(n >= 1.0)) return 0;
  Tick step = n >= static_cast<double>(kSegmentTicks) ? kSegmentTicks
                                                      : std::bit_floor(static_cast<Tick>(n));
  if (ti != 0) step = std::min(step, ti & (~ti + 1));  // the lowest set bit of ti divides it
  return step;
}

//! The bin of a step of `ticks` ticks (0: the whole segment; ticks a power of two).
inline int bin_of(Tick ticks) {
  return kMaxBin - std::bit_width(ticks) + 1;
}

}  // namespace virial::integrate
