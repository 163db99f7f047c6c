#include "driver/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace virial::driver {
namespace {
std::string hms(double seconds) {
  if (!(seconds >= 0) || seconds > 1e8) return "--:--:--";
  const auto s = static_cast<long>(seconds);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%02ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}
}  // namespace

ProgressLine::ProgressLine(double t_begin, double t_end, bool ln_a)
    : tty_(isatty(STDERR_FILENO) != 0), ln_a_(ln_a), t_begin_(t_begin), t_end_(t_end) {}

ProgressLine::~ProgressLine() {
  if (tty_ && drawn_) std::fputc('\n', stderr);
}

void ProgressLine::update(double time, std::uint64_t step, double dt, double rel_err, double wall,
                          std::size_t n_active) {
  updates_ += n_active;
  if (!tty_ || (wall - last_draw_ < 0.25 && time < t_end_)) return;
  last_draw_ = wall;
  const double rate = wall > 0 ? static_cast<double>(updates_) / wall : 0;
  const double frac = (time - t_begin_) / (t_end_ - t_begin_);
  const double eta = frac > 0 ? wall * (1 - frac) / frac : -1;
  char err[32] = "";
  if (!std::isnan(rel_err)) std::snprintf(err, sizeof err, "|dE/E| %-8.2e ", rel_err);
  std::fprintf(stderr, "\r  %s = %-9.5g / %g  step %-7llu dt %-9.3e %s%8.3g particles/s  left %s ",
               ln_a_ ? "a" : "t", ln_a_ ? std::exp(time) : time, ln_a_ ? std::exp(t_end_) : t_end_,
               static_cast<unsigned long long>(step), dt, err, rate, hms(eta).c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressLine::message(const std::string& text) {
  if (tty_ && drawn_) std::fputc('\n', stderr);
  drawn_ = false;
  std::printf("%s\n", text.c_str());
  std::fflush(stdout);
}

}  // namespace virial::driver
