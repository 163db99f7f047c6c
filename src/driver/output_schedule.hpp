#pragma once
//! When snapshots are due: every `interval` of simulated time from t_begin,
//! at each extra time, and at t_end. Steps are shortened to land on them.
#include <string>
#include <vector>

namespace virial::driver {

class OutputSchedule {
 public:
  //! All output times in (t_begin, t_end], sorted, duplicates (within 1e-12
  //! relative) merged; the extra times outside it are dropped (warnings()).
  OutputSchedule(double t_begin, double t_end, double interval, std::vector<double> extra);
  //! The first output time strictly after t, or a negative value when none.
  double next_after(double t) const;
  //! True when an output time follows t (times may be negative: ln a).
  bool has_next_after(double t) const { return !times_.empty() && next_index(t) < times_.size(); }
  //! The time-ordered list.
  const std::vector<double>& times() const { return times_; }
  //! One sentence per extra time outside (t_begin, t_end], which has no snapshot.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  std::size_t next_index(double t) const;
  std::vector<double> times_;
  std::vector<std::string> warnings_;
};

//! Shortens a step dt so that the run lands exactly on `target`: the whole
//! remainder when dt reaches it, half of it when dt would leave less than a
//! half step behind (no tiny last step).
double step_towards(double dt, double time, double target, bool& lands);

}  // namespace virial::driver
