#include "seareq/actuator/ideal.hpp"

#include <gtest/gtest.h>

namespace seareq::actuator {
namespace {

TEST(IdealActuator, DeliversTheCommandedTorque) {
  constexpr IdealActuator ideal;
  static_assert(ideal_output_torque(ideal, 12.5) == 12.5);
  static_assert(IdealActuator::kStateSize == 0);
  for (double tau : {-300.0, -1e-9, 0.0, 42.0}) EXPECT_EQ(ideal_output_torque(ideal, tau), tau);
}

}  // namespace
}  // namespace seareq::actuator
