// The terminal's lines for a leg-design round (results.hpp: design_round_summary), and with them the
// reachable fraction per posture rule when the round compares rules (issue 14 item 4).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "seareq/core/error.hpp"
#include "seareq/io/results.hpp"

namespace seareq::io {
namespace {

std::string percent(double fraction) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g %%", 100.0 * fraction);
  return b;
}

// λ's rule in words where it has a name (docs/method.md §4, "the coupled ankle").
std::string rule_name(double lambda) {
  std::string s = "λ = " + format_number(lambda);
  if (lambda == 1.0) s += " (the pantograph's shape)";
  if (lambda == 0.0) s += " (a locked ankle)";
  return s;
}

}  // namespace

std::string design_round_summary(const study::RoundResult& round, const study::StudyResult& result) {
  const study::StudyConfig& c = result.config;
  const std::string x_key = study::key_of(c, round.spec.x.param), y_key = study::key_of(c, round.spec.y.param);
  const std::size_t nx = round.x_values.size(), ny = round.y_values.size();
  std::string out = "round " + round.spec.name + " (leg design): " + std::to_string(nx) + " x " + std::to_string(ny) +
                    " legs over " + x_key + " and " + y_key;
  if (round.design_points.empty() || round.design_points.size() != nx * ny) return out + "\n";
  std::size_t best = 0, worst = 0, bounded = 0;
  for (std::size_t p = 0; p < round.design_points.size(); ++p) {
    const double f = round.design_points[p].reachable_fraction;
    if (f > round.design_points[best].reachable_fraction) best = p;
    if (f < round.design_points[worst].reachable_fraction) worst = p;
    bounded += !std::isnan(round.design_points[p].repeat_bound);
  }
  out += ", reachable fraction " + percent(round.design_points[worst].reachable_fraction) + " to " +
         percent(round.design_points[best].reachable_fraction) + " of the " + std::to_string(result.samples.n) +
         " gaits (most at " + x_key + " = " + format_number(round.x_values[best / ny]) + ", " + y_key + " = " +
         format_number(round.y_values[best % ny]) + ")";
  if (!round.spec.repeat.empty())
    out += "; round " + round.spec.repeat + " repeated, a bound found on " + std::to_string(bounded) + " of " +
           std::to_string(round.design_points.size()) + " legs";
  out += "; round-" + round.spec.name + ".csv\n";

  // Posture rules compared: λ of the coupled rule on one axis. One line per rule, its fraction at each value of
  // the other axis (x-major grid: point i·ny + j).
  const bool on_x = x_key == "robot.ankle_knee_ratio", on_y = y_key == "robot.ankle_knee_ratio";
  if (!on_x && !on_y) return out;
  const std::vector<double>& rules = on_x ? round.x_values : round.y_values;
  const std::vector<double>& other = on_x ? round.y_values : round.x_values;
  out += "  reachable fraction per posture rule (coupled, θ_ankle = −λ θ_knee), at " + (on_x ? y_key : x_key) + " =";
  for (std::size_t k = 0; k < other.size(); ++k) out += (k ? ", " : " ") + format_number(other[k]);
  out += ":\n";
  for (std::size_t r = 0; r < rules.size(); ++r) {
    out += "    " + rule_name(rules[r]) + ":";
    for (std::size_t k = 0; k < other.size(); ++k) {
      const std::size_t p = on_x ? r * ny + k : k * ny + r;
      out += (k ? ", " : " ") + percent(round.design_points[p].reachable_fraction);
    }
    out += "\n";
  }
  return out;
}

}  // namespace seareq::io
