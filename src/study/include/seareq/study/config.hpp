#pragma once
// The study's configuration: every choice of the method (docs/method.md), with the paper's values as defaults
// (paper_study()). The io layer reads and writes it as TOML; this layer only runs it.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "seareq/actuator/sea.hpp"
#include "seareq/leg/chain.hpp"
#include "seareq/leg/posture.hpp"
#include "seareq/sampling/box.hpp"
#include "seareq/sampling/draw.hpp"
#include "seareq/sim/leg_trial.hpp"
#include "seareq/slip/shooting.hpp"

namespace seareq::study {

// The four SEA parameters of Eq. 10, in this order everywhere (config keys in parentheses).
enum class SeaParam { omega_n, xi, ks, rho };  // omega_n_hz [Hz], xi [-], ks [N·m/rad], rho [1/s]
inline constexpr std::array<SeaParam, 4> kSeaParams{SeaParam::omega_n, SeaParam::xi, SeaParam::ks, SeaParam::rho};
std::string_view key_of(SeaParam p);  // "omega_n_hz", "xi", "ks", "rho"
std::optional<SeaParam> parse_sea_param(std::string_view key);

// A number given literally or taken from an earlier round's requirement on the same parameter
// (from_round non-empty; `value` is then filled in when that round has run).
struct ValueSource {
  double value = 0.0;        // in the config's units (Hz for omega_n)
  std::string from_round;    // "" for a literal
};

struct Axis {
  SeaParam param;
  ValueSource min, max;
  int points = 5;            // ≥ 2, uniformly spaced, both ends included
};

struct FixedValue {
  SeaParam param;
  ValueSource value;
};

// docs/method.md §6. rmse_max: RMSE ≤ value (m). reduction_min: RMSE ≤ (1 − value)·RMSE at the least demanding corner
// of this round's grid, or of round `round`'s grid when given (a refining round keeps the first round's
// reference: measured against its own, already good, corner the paper's 93.9 % could never be met).
// rmse_of_round: RMSE ≤ the pooled RMSE at the chosen corner of round `round` ("no worse than before").
struct Criterion {
  enum class Kind { rmse_max, reduction_min, rmse_of_round };
  Kind kind = Kind::reduction_min;
  double value = 0.939;
  std::string round;
};
std::string_view to_string(Criterion::Kind kind);

struct RoundSpec {
  std::string name;
  Axis x, y;                       // the swept pair
  std::array<FixedValue, 2> fixed; // the other two
  Criterion criterion;
};

// Which way each parameter is harder to build (docs/method.md §6): ωn, ξ higher; Ks, ρ lower.
enum class Demanding { higher, lower };
std::string_view to_string(Demanding d);

struct StudyConfig {
  sim::LegSetup leg{};                     // robot, posture, controller gains, tolerances, rmse_points
  leg::MassModel mass_model = leg::MassModel::distal_point;
  sampling::ParameterBox box = sampling::slip_box();
  sampling::SamplingSpec sampling{sampling::SamplingMethod::ihs, 300, 1, 5, false};
  slip::ShootingOptions shooting{};
  actuator::SeaInitial sea_initial = actuator::SeaInitial::steady;
  bool ideal_actuators_in_rounds = false;  // diagnostic: every round must then give RMSE 0
  std::vector<RoundSpec> rounds;
  std::array<Demanding, 4> demanding{Demanding::higher, Demanding::higher, Demanding::lower, Demanding::lower};
  std::string output_dir = "seareq-out/paper";
};

// The paper's study (docs/method.md §5–6): Table 1 box, N = 300 IHS (seed 1, D = 5), rounds I–III.
StudyConfig paper_study();

// Checks the rounds' structure and references (the config loader checks the same, with locations, so a loaded
// config always passes); throws InputError naming the config key ("rounds[1].x.min", "rounds[0].criterion.round").
void validate_rounds(const StudyConfig& config);

}  // namespace seareq::study
