// examples/actuators/paper-point.toml and study-requirement.toml against the default study: what their comments
// claim (the paper's 35 Hz point fails the study's threshold; the point round I requires passes), each check's
// per-gait RMSE equal to round I's at the same grid point, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "seareq/core/units.hpp"
#include "seareq/io/actuator_file.hpp"
#include "seareq/study/check.hpp"
#include "seareq/study/pipeline.hpp"

namespace seareq::io {
namespace {

namespace fs = std::filesystem;

const fs::path kActuators = fs::path(SEAREQ_TEST_DATA_DIR) / ".." / ".." / "examples" / "actuators";

// The default study's round I alone (the check's threshold is its first round's).
struct RoundOne {
  study::StudyConfig config = study::paper_study();
  study::StudyResult result;
  RoundOne() {
    config.rounds.resize(1);
    result = study::run_study(config);
  }
  const study::RoundResult& round() const { return result.rounds.front(); }
  const study::GridPoint& grid_point(double omega_n_hz, double xi) const {
    for (const study::GridPoint& g : round().grid)
      if (g.values[0] == omega_n_hz && g.values[1] == xi) return g;
    ADD_FAILURE() << "no grid point at " << omega_n_hz << " Hz, xi " << xi;
    return round().grid.front();
  }
};

const RoundOne& round_one() {
  static const RoundOne r;
  return r;
}

void expect_the_rounds_rmse(const study::CheckResult& check, const study::GridPoint& g) {
  ASSERT_EQ(check.gaits.size(), g.per_sample_rmse_m.size());
  for (std::size_t s = 0; s < check.gaits.size(); ++s)
    EXPECT_EQ(check.gaits[s].rmse_m, g.per_sample_rmse_m[s]) << "gait " << check.gaits[s].id;
  EXPECT_EQ(check.pooled_rmse_m, g.rmse_m);
}

TEST(ActuatorExamples, ThePapersPointFailsTheDefaultStudyAsItsCommentSays) {
  const RoundOne& r = round_one();
  ASSERT_TRUE(r.round().ran);
  const study::CheckResult check = study::run_check(r.config, load_actuator_file(kActuators / "paper-point.toml"));
  expect_the_rounds_rmse(check, r.grid_point(35.0, 0.65));
  EXPECT_EQ(check.threshold_m, r.round().requirement.threshold_m);
  EXPECT_FALSE(check.pass);
  // The figures the comment gives, to the digits it gives them.
  EXPECT_NEAR(check.pooled_rmse_m * 1e3, 0.9541, 5e-5);
  EXPECT_NEAR(check.threshold_m * 1e3, 0.5699, 5e-5);
  EXPECT_NEAR(1.0 - check.pooled_rmse_m / r.round().requirement.reference_rmse_m, 0.898, 5e-4);
  // Round I's own bound lies above 35 Hz at xi = 0.3 and 0.65 (lines along omega_n come first, one per xi).
  ASSERT_TRUE(r.round().point.bound_for_any.has_value());
  EXPECT_NEAR(*r.round().point.bound_for_any, 46.53, 5e-3);
  int lines_at_the_papers_xi = 0;
  for (const study::FrontierLine& line : r.round().frontier)
    if (line.fixed_index == 2 && line.fixed_value == 0.65) {
      EXPECT_NEAR(line.crossing, 45.88, 5e-3);
      ++lines_at_the_papers_xi;
    }
  EXPECT_EQ(lines_at_the_papers_xi, 1);
}

TEST(ActuatorExamples, ThePointRoundOneRequiresPasses) {
  const RoundOne& r = round_one();
  const sim::ActuatorSet actuators = load_actuator_file(kActuators / "study-requirement.toml");
  const study::CheckResult check = study::run_check(r.config, actuators);
  expect_the_rounds_rmse(check, r.grid_point(47.5, 0.3));
  EXPECT_TRUE(check.pass);
  EXPECT_NEAR(check.pooled_rmse_m * 1e3, 0.5474, 5e-5);
  // At or above the requirement for any xi.
  EXPECT_GE(rad_s_to_hz(actuators.joints[0].parametric.sea.omega_n_rad_s), *r.round().point.bound_for_any);
}

// The other examples' comments: each verdict and figure they state, to the digits they state it, on the default
// study (the check's threshold is round I's, 0.570 mm).
TEST(ActuatorExamples, TheOtherExamplesDoWhatTheirCommentsSay) {
  const RoundOne& r = round_one();
  const auto check_of = [&r](const char* file) { return study::run_check(r.config, load_actuator_file(kActuators / file)); };
  const auto count_of = [](const study::CheckResult& c, const std::string& reason) {
    const auto it = c.reason_counts.find(reason);
    return it == c.reason_counts.end() ? 0 : it->second;
  };
  // hebi-x8-9.toml: "expect this actuator to fail on speed" (3.142 rad/s against a leg turning at ~9-14 rad/s).
  const study::CheckResult hebi = check_of("hebi-x8-9.toml");
  EXPECT_FALSE(hebi.pass);
  EXPECT_GT(count_of(hebi, "speed"), hebi.n_gaits / 2) << "the torque-speed line acts in most gaits";
  // anymal-d-drive.toml: fails on tracking, 1.257 mm; its peak never binds, its line in one gait for ~2 ms.
  const study::CheckResult anymal = check_of("anymal-d-drive.toml");
  EXPECT_FALSE(anymal.pass);
  EXPECT_NEAR(anymal.pooled_rmse_m * 1e3, 1.257, 5e-4);
  EXPECT_EQ(count_of(anymal, "torque"), 0);
  EXPECT_EQ(count_of(anymal, "speed"), 1);
  EXPECT_EQ(count_of(anymal, "tracking"), anymal.n_gaits);
  // The physical SEA whose Eqs. 6-9 give the paper's point, continuous (1.728 mm) and sampled at 4 kHz with its
  // sensors (1.732 mm): both fail, as Eq. 10 at the point does (0.954 mm, paper-point.toml).
  const study::CheckResult physical = check_of("physical-paper-point.toml");
  EXPECT_FALSE(physical.pass);
  EXPECT_NEAR(physical.pooled_rmse_m * 1e3, 1.728, 5e-4);
  const study::CheckResult sampled = check_of("physical-sampled-loop.toml");
  EXPECT_FALSE(sampled.pass);
  EXPECT_NEAR(sampled.pooled_rmse_m * 1e3, 1.732, 5e-4);
  // paper-point-1khz.toml: 1.401 mm, 0.45 mm more than the continuous controller's 0.954 mm.
  const study::CheckResult khz = check_of("paper-point-1khz.toml");
  EXPECT_FALSE(khz.pass);
  EXPECT_NEAR(khz.pooled_rmse_m * 1e3, 1.401, 5e-4);
  EXPECT_NEAR((khz.pooled_rmse_m - r.grid_point(35.0, 0.65).rmse_m) * 1e3, 0.45, 5e-3);
}

}  // namespace
}  // namespace seareq::io
