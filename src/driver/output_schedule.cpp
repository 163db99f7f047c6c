#include "driver/output_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace virial::driver {
namespace {
bool same_time(double a, double b) {
  return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b));
}
}  // namespace

OutputSchedule::OutputSchedule(double t_begin, double t_end, double interval,
                               std::vector<double> extra) {
  if (interval > 0) {
    for (long k = 1;; ++k) {
      const double t = t_begin + k * interval;  // no accumulated round-off
      if (t > t_end && !same_time(t, t_end)) break;
      times_.push_back(same_time(t, t_end) ? t_end : t);
    }
  }
  for (double t : extra) {
    if (t > t_begin && !same_time(t, t_begin) && (t < t_end || same_time(t, t_end))) {
      times_.push_back(t);
    } else {
      char w[256];
      std::snprintf(w, sizeof w,
                    "output.extra_times: %.9g is %s, so it has no snapshot (the run covers "
                    "t = %.9g to %.9g; snapshot_0000 is the start)",
                    t, t > t_end ? "after time.t_end" : "not after the start", t_begin, t_end);
      warnings_.emplace_back(w);
    }
  }
  times_.push_back(t_end);
  std::sort(times_.begin(), times_.end());
  std::vector<double> merged;
  for (double t : times_) {
    if (merged.empty() || !same_time(merged.back(), t)) merged.push_back(t);
  }
  times_ = std::move(merged);
}

std::size_t OutputSchedule::next_index(double t) const {
  std::size_t k = 0;
  while (k < times_.size() && !(times_[k] > t && !same_time(times_[k], t))) ++k;
  return k;
}

double OutputSchedule::next_after(double t) const {
  const std::size_t k = next_index(t);
  return k < times_.size() ? times_[k] : -1;
}

double step_towards(double dt, double time, double target, bool& lands) {
  const double remaining = target - time;
  lands = false;
  if (dt >= remaining * (1 - 1e-12)) {
    lands = true;
    return remaining;
  }
  if (dt > 0.5 * remaining) return 0.5 * remaining;
  return dt;
}

}  // namespace virial::driver
