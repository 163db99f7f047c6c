#pragma once
//! The one-line progress display of a run: time, step, dt, energy error so
//! far, particle updates per second and estimated time left. Redrawn in place
//! on a terminal; silent when stderr is not a terminal (batch logs stay clean).
#include <cstdint>
#include <string>

namespace virial::driver {

class ProgressLine {
 public:
  //! t_begin..t_end is the simulated interval of this run; `ln_a`: the
  //! variable is ln a (cosmological runs), shown as a = exp(variable).
  ProgressLine(double t_begin, double t_end, bool ln_a = false);
  ~ProgressLine();
  //! Redraws the line (at most a few times per second); n_active: the
  //! particles whose forces this step computed (particle updates per second);
  //! rel_energy_error NaN: not shown (cosmological runs do not conserve E_tot).
  void update(double time, std::uint64_t step, double dt, double rel_energy_error, double wall,
              std::size_t n_active);
  //! Prints a message on its own line (keeps the progress line intact).
  void message(const std::string& text);

 private:
  bool tty_;
  bool ln_a_;
  double t_begin_, t_end_;
  double last_draw_ = -1;
  std::uint64_t updates_ = 0;
  bool drawn_ = false;
};

}  // namespace virial::driver
