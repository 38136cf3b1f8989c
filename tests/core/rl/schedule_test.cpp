// Schedules as functions of progress_remaining.
#include <gtest/gtest.h>

#include "core/rl/common/schedules.h"

namespace dojo::rl {
namespace {

TEST(Schedules, ConstantAndLinear) {
  EXPECT_DOUBLE_EQ(scheduleValue(ScheduleKind::Constant, 0.2, 0.3), 0.2);
  EXPECT_DOUBLE_EQ(scheduleValue(ScheduleKind::Linear, 1e-3, 1.0), 1e-3);
  EXPECT_DOUBLE_EQ(scheduleValue(ScheduleKind::Linear, 1e-3, 0.25), 2.5e-4);
  EXPECT_DOUBLE_EQ(scheduleValue(ScheduleKind::Linear, 1e-3, -0.5), 0.0);
  EXPECT_DOUBLE_EQ(scheduleValue(ScheduleKind::Linear, 1e-3, 2.0), 1e-3);
}

TEST(Schedules, LinearInterpolationHoldsEndAfterFraction) {
  // SB3's get_linear_fn(1.0, 0.05, 0.1): ε-greedy exploration.
  EXPECT_DOUBLE_EQ(linearInterpolation(1.0, 0.05, 0.1, 1.0), 1.0);
  EXPECT_NEAR(linearInterpolation(1.0, 0.05, 0.1, 0.95), 0.525, 1e-12);
  EXPECT_DOUBLE_EQ(linearInterpolation(1.0, 0.05, 0.1, 0.5), 0.05);
  EXPECT_DOUBLE_EQ(linearInterpolation(1.0, 0.05, 0.1, 0.0), 0.05);
}

TEST(Schedules, NamesRoundTrip) {
  const auto& names = scheduleKindNames();
  ASSERT_EQ(names.size(), 2u);
  EXPECT_EQ(names[0].first, "constant");
  EXPECT_EQ(names[1].second, ScheduleKind::Linear);
}

}  // namespace
}  // namespace dojo::rl
