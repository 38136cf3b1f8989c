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

// ML-Agents' DecayedValue: (initial − floor)·(1 − step/max_steps) + floor, for its three floors.
TEST(Schedules, LinearWithFloorsAtStartMiddleAndEnd) {
  struct Case {
    double initial, floor;
  };
  for (const Case c : {Case{3e-4, 1e-10}, Case{0.2, 0.1}, Case{0.005, 1e-5}}) {
    EXPECT_DOUBLE_EQ(scheduleValue(ScheduleKind::Linear, c.initial, 1.0, c.floor), c.initial);
    EXPECT_NEAR(scheduleValue(ScheduleKind::Linear, c.initial, 0.5, c.floor), (c.initial + c.floor) / 2, 1e-15);
    EXPECT_NEAR(scheduleValue(ScheduleKind::Linear, c.initial, 0.25, c.floor), c.floor + 0.25 * (c.initial - c.floor),
                1e-15);
    EXPECT_DOUBLE_EQ(scheduleValue(ScheduleKind::Linear, c.initial, 0.0, c.floor), c.floor);
    EXPECT_DOUBLE_EQ(scheduleValue(ScheduleKind::Linear, c.initial, -1.0, c.floor), c.floor);  // past the end
    EXPECT_DOUBLE_EQ(scheduleValue(ScheduleKind::Constant, c.initial, 0.0, c.floor), c.initial);
  }
  // ε: 0.2 at the start, 0.15 half-way, 0.1 at the end (not 0 as SB3's linear schedule).
  EXPECT_NEAR(scheduleValue(ScheduleKind::Linear, 0.2, 0.5, 0.1), 0.15, 1e-15);
  EXPECT_DOUBLE_EQ(scheduleValue(ScheduleKind::Linear, 0.2, 0.0), 0.0);
  // Floor 0 is exactly SB3's initial · progress_remaining.
  EXPECT_EQ(scheduleValue(ScheduleKind::Linear, 1e-3, 0.3, 0.0), 1e-3 * 0.3);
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
