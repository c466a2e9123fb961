#pragma once
// The study's configuration: every choice of the method (docs/method.md), with the paper's values as defaults
// (paper_study()). The io layer reads and writes it as TOML; this layer only runs it.

#include <array>
#include <compare>
#include <functional>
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
#include "seareq/study/actuators.hpp"
#include "seareq/slip/shooting.hpp"

namespace seareq::study {

// The four SEA parameters of Eq. 10, in this order everywhere (config keys in parentheses).
enum class SeaParam { omega_n, xi, ks, rho };  // omega_n_hz [Hz], xi [-], ks [N·m/rad], rho [1/s]
inline constexpr std::array<SeaParam, 4> kSeaParams{SeaParam::omega_n, SeaParam::xi, SeaParam::ks, SeaParam::rho};
std::string_view key_of(SeaParam p);  // "omega_n_hz", "xi", "ks", "rho"
std::optional<SeaParam> parse_sea_param(std::string_view key);

// Which way each parameter is harder to build (docs/method.md §6): ωn, ξ higher; Ks, ρ lower.
enum class Demanding { higher, lower };
std::string_view to_string(Demanding d);

// ---- Round parameters (issues 14 and 18): what a round may sweep. ----
// One of the four SEA parameters (index 0–3, in SeaParam order) or a numeric config key the study sweeps
// (index 4 + k: StudyConfig::key_params[k], e.g. "actuator.knee.peak_torque_nm"). The SEA parameters are one
// case of it: a SeaParam converts implicitly, and every point of a study carries the values of all of them.
inline constexpr int kMaxKeyParams = 8;                     // distinct swept keys in one study, at most
inline constexpr int kMaxRoundParams = 4 + kMaxKeyParams;
struct RoundParam {
  int index = 0;
  constexpr RoundParam() = default;
  constexpr RoundParam(SeaParam p) : index(static_cast<int>(p)) {}  // NOLINT: a SEA parameter is a round parameter
  constexpr explicit RoundParam(int i) : index(i) {}
  constexpr explicit operator int() const { return index; }
  constexpr bool is_sea() const { return index < 4; }
  constexpr SeaParam sea() const { return static_cast<SeaParam>(index); }  // only when is_sea()
  friend constexpr auto operator<=>(RoundParam, RoundParam) = default;
};

// The values of every round parameter at one point: ωn [Hz], ξ, Ks [N·m/rad], ρ [1/s], then the study's swept
// keys in their own units (the config's value where the round does not sweep one); unused entries are 0.
static_assert(kMaxRoundParams == kPointValueCount);  // PointValues is declared in actuators.hpp

// A config key a round sweeps. The config loader (io) resolves the path once, into `get` and `set` on a
// StudyConfig, so a point applies its values without string lookups. `robot` keys change the leg: stages 2–3
// (Shooting K and the ideal leg) are run again for every point (a leg-design round, docs/method.md §6).
struct KeyParam {
  std::string path;    // as the config writes it: "actuator.knee.peak_torque_nm", "robot.links[1].length_m"
  std::string unit;    // "N·m", "" for none
  Demanding demanding{};
  bool robot = false;
  std::function<double(const StudyConfig&)> get;
  std::function<void(StudyConfig&, double)> set;
};

// A number given literally or taken from an earlier round's requirement on the same parameter
// (from_round non-empty; `value` is then filled in when that round has run). What an earlier round gives:
//   - as a fixed value: its requirement point's value of the parameter (the refined crossing when the parameter
//     is the one it bounds, else the grid line or fixed value the point lies on);
//   - as an axis end: for the parameter it bounds, the grid value of the crossing's bracket on that end's side
//     (the least demanding end takes the failing grid neighbour, the most demanding end the holding one), so
//     the refining round's range contains the crossing; otherwise the value as for a fixed value.
struct ValueSource {
  double value = 0.0;        // in the config's units (Hz for omega_n)
  std::string from_round;    // "" for a literal
};

struct Axis {
  RoundParam param;
  ValueSource min, max;
  int points = 5;            // ≥ 2, uniformly spaced, both ends included
};

struct FixedValue {
  SeaParam param;  // a key the round does not sweep keeps the config's value
  ValueSource value;
};

// The statistic of the per-sample RMSEs at one SEA point that a criterion bounds (docs/method.md §6):
// pooled is Eq. 11, sqrt(mean of squares); p95 the 95th percentile (linear interpolation); max the worst sample.
enum class Statistic { pooled, p95, max };
std::string_view to_string(Statistic s);

// docs/method.md §6. rmse ("rmse_m"; "rmse_max_m" is its old name, still read): statistic ≤ value (m).
// reduction_min: statistic ≤ (1 − value)·statistic at the reference point: `reference` when any of its entries
// is set (unset swept entries take the round's least demanding end, unset fixed ones the round's fixed value;
// evaluated by its own SEA runs when not on the grid), else the least demanding corner of this round's grid,
// or round `round`'s reference when given (a refining round keeps the first round's reference: measured against
// its own, already good, corner the paper's 93.9 % could never be met).
// rmse_of_round: statistic ≤ the threshold round `round` held its requirement to ("no worse than before": its
// requirement point sits on its frontier, where the statistic equals that threshold).
struct Criterion {
  enum class Kind { rmse, reduction_min, rmse_of_round };
  Kind kind = Kind::reduction_min;
  double value = 0.939;
  std::string round;
  Statistic statistic = Statistic::pooled;
  std::array<std::optional<double>, 4> reference{};  // per SeaParam, config units; all unset: the default
};
std::string_view to_string(Criterion::Kind kind);

struct RoundSpec {
  std::string name;
  Axis x, y;                       // the swept pair
  std::vector<FixedValue> fixed;   // the SEA parameters not swept (two, three or all four)
  Criterion criterion;
  // A lookup round (config key rounds[].lookup) maps a trade-off (its frontier, e.g. ωn_min as a function of
  // Ks) and sets no final requirement: the study's requirement on a parameter comes from the latest non-lookup
  // round sweeping it. The paper study's round IV is one.
  bool lookup = false;
  // A leg-design round (both axes robot keys): an earlier SEA round to run again on every point's leg
  // ("" for none); the criterion and fixed values are then not used.
  std::string repeat;
};


// How frontiers are refined and their uncertainty estimated (docs/method.md §6); the [frontier] config keys.
struct FrontierOptions {
  double rel_tol = 1e-4;         // TOMS 748 stops when the bracket is this narrow relative to the crossing
  int max_evaluations = 40;      // per crossing; a bracket not narrowed by then is reported as it stands
  int bootstrap_resamples = 1000;  // B of the percentile bootstrap; 0 turns it off (ci95 then absent)
  int bootstrap_seed = 0;        // 0: derived from sampling.seed
};

// Where the leg's links came from when a URDF gave them ([robot] urdf, urdf_joints, urdf_tip, docs/config.md):
// the config loader imports the file into leg.chain's links; this only names the source. A written config
// spells the imported links out as [[robot.links]] (so it reproduces the run even if the file changes later)
// and names the file in a comment.
struct UrdfSource {
  std::string path;                 // as given in the config; empty when the links are the config's own
  std::string resolved_path;        // the file read (relative paths are relative to the config file)
  std::vector<std::string> joints;  // the leg's joints from the body down
  std::string tip;                  // the link whose origin is the contact point
  std::string fnv1a64;              // FNV-1a of the file's text as imported (16 hex digits)
};

struct StudyConfig {
  sim::LegSetup leg{};                     // robot, posture, controller gains, tolerances, rmse_points
  UrdfSource urdf{};                       // set when [robot] urdf gave the links
  leg::MassModel mass_model = leg::MassModel::distal_point;
  sampling::ParameterBox box = sampling::slip_box();
  sampling::SamplingSpec sampling{sampling::SamplingMethod::ihs, 300, 1, 5, false};
  slip::ShootingOptions shooting{};
  actuator::SeaInitial sea_initial = actuator::SeaInitial::steady;
  bool ideal_actuators_in_rounds = false;  // diagnostic: every round must then give RMSE 0
  ActuatorTables actuators{};              // [actuator.*]: the SEA trials' actuators (actuators.hpp)
  sim::ControllerSampling controller_sampling{};  // [controller] rate_hz, delay_samples, sensors (0: continuous)
  std::vector<RoundSpec> rounds;
  std::vector<KeyParam> key_params;  // the keys the rounds sweep, in order of first use (RoundParam 4 + k)
  // Per RoundParam index: the SEA parameters' directions, then each swept key's (KeyParam::demanding).
  std::array<Demanding, kMaxRoundParams> demanding{Demanding::higher, Demanding::higher, Demanding::lower,
                                                   Demanding::lower};
  FrontierOptions frontier{};
  std::string output_dir = "seareq-out/paper";
};

// The key a round parameter is written by: "omega_n_hz", …, or a swept key's path.
std::string key_of(const StudyConfig& config, RoundParam p);
std::string unit_of(const StudyConfig& config, RoundParam p);  // "Hz", "", "N·m/rad", "1/s" or the key's
// The values of a point at the SEA values `sea`: the swept keys at the config's values.
PointValues point_values(const StudyConfig& config, const std::array<double, 4>& sea);
// Number of meaningful entries of a PointValues: 4 + key_params.size().
inline int param_count(const StudyConfig& config) { return 4 + static_cast<int>(config.key_params.size()); }
// True when a round sweeps a robot key (a leg-design round).
bool is_design_round(const StudyConfig& config, const RoundSpec& round);

// The paper's study (docs/method.md §5–6): Table 1 box, N = 300 IHS (seed 1, D = 5), rounds I–III, and the
// lookup round IV (ωn × Ks at the required ξ and ρ, beyond the paper).
StudyConfig paper_study();

// Checks the rounds' structure and references (the config loader checks the same, with locations, so a loaded
// config always passes); throws InputError naming the config key ("rounds[1].x.min", "rounds[0].criterion.round").
void validate_rounds(const StudyConfig& config);

}  // namespace seareq::study
