#pragma once
// Private to the io layer: the pieces of the key table (config_keys*.cpp) and the shorthands its entries use.

#include <vector>

#include "seareq/io/config_schema.hpp"

namespace seareq::io::detail {

// (lo, hi), [lo, hi], (lo, hi], [lo, hi).
constexpr Bounds in_open(double lo, double hi) { return {lo, hi, true, true}; }
constexpr Bounds in_closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr Bounds in_open_closed(double lo, double hi) { return {lo, hi, true, false}; }

// Each appends its sections' keys, in file order.
void add_robot_keys(std::vector<ConfigKey>& keys);     // [robot], [[robot.links]]
void add_control_keys(std::vector<ConfigKey>& keys);   // [controller], [slip.box], [sampling]
void add_shooting_keys(std::vector<ConfigKey>& keys);  // [shooting], [shooting.integration], [integration]
void add_sea_keys(std::vector<ConfigKey>& keys);       // [sea], [sea.integration]
void add_round_keys(std::vector<ConfigKey>& keys);     // [[rounds]], [requirements], [output]

// Actuators as they are built (issue 18; config_keys_actuator.cpp).
void add_controller_sampling_keys(std::vector<ConfigKey>& keys);  // [controller] rate_hz, delay, sensors
void add_actuator_keys(std::vector<ConfigKey>& keys);  // [actuator.all], [actuator.ankle], .knee, .hip
inline constexpr int kAllTable = 3;                    // [actuator.all]'s index after the three joints

}  // namespace seareq::io::detail
