//! The output schedule that makes steps land on snapshot times.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "driver/output_schedule.hpp"

namespace virial::driver {
namespace {

TEST(OutputSchedule, IntervalsExtrasAndEnd) {
  OutputSchedule s(0.0, 0.35, 0.1, {0.25, 0.3, 0.9});
  const std::vector<double> want{0.1, 0.2, 0.25, 0.3, 0.35};
  ASSERT_EQ(s.times().size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) EXPECT_NEAR(s.times()[k], want[k], 1e-15);
  EXPECT_DOUBLE_EQ(s.next_after(0.2), 0.25);
  EXPECT_LT(s.next_after(0.35), 0);
}

// Extra times outside (t_begin, t_end] get no snapshot; each is named in a
// warning that says which side of the run it lies on.
TEST(OutputSchedule, ExtraTimesOutsideTheRunAreWarnedAbout) {
  OutputSchedule s(0.1, 0.35, 0, {0.0, 0.1, 0.2, 0.35, 0.9});
  const std::vector<double> want{0.2, 0.35};
  EXPECT_EQ(s.times(), want);
  ASSERT_EQ(s.warnings().size(), 3u);
  EXPECT_NE(s.warnings()[0].find("output.extra_times: 0 is not after the start"), std::string::npos)
      << s.warnings()[0];
  EXPECT_NE(s.warnings()[1].find("0.1 is not after the start"), std::string::npos)
      << s.warnings()[1];
  EXPECT_NE(s.warnings()[2].find("0.9 is after time.t_end"), std::string::npos) << s.warnings()[2];
  EXPECT_TRUE(OutputSchedule(0.0, 1.0, 0.5, {0.25, 1.0}).warnings().empty());
}

TEST(OutputSchedule, StepsLandExactlyWithoutTinyRemainders) {
  bool lands = false;
  EXPECT_DOUBLE_EQ(step_towards(0.3, 0.0, 0.25, lands), 0.25);
  EXPECT_TRUE(lands);
  EXPECT_DOUBLE_EQ(step_towards(0.2, 0.0, 0.25, lands), 0.125);
  EXPECT_FALSE(lands);
  EXPECT_DOUBLE_EQ(step_towards(0.05, 0.0, 0.25, lands), 0.05);
}

}  // namespace
}  // namespace virial::driver
