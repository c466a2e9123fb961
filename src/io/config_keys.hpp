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

}  // namespace seareq::io::detail
