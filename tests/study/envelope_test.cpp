// The envelope a motor is chosen by (study/envelope.hpp): taken at the requirement point with the study's
// actuators, consistent with the spring law, the same for any threads, and the same as `check` of that point.
#include "seareq/study/envelope.hpp"

#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include "seareq/core/units.hpp"
#include "seareq/study/executor.hpp"
#include "seareq/study/pipeline.hpp"
#include "support/memory_store.hpp"
#include "support/sanitized.hpp"
#include "support/small_study.hpp"

namespace seareq::study {
namespace {

// Under the sanitizers the studies' rounds are 2 × 2 (their corners): the envelope is taken at the requirement
// point whatever the grid.
constexpr int kEnvelopePoints = test::case_count(3, 2);

TEST(RequirementEnvelope, IsCheckOfTheRequirementPointAndObeysTheSpring) {
  const StudyConfig config = test::small_paper_study(24, kEnvelopePoints);
  const StudyResult result = run_study(config);
  const std::optional<RequirementEnvelope>& e = result.requirement_envelope;
  ASSERT_TRUE(e.has_value());
  const RoundResult* last = nullptr;
  for (const RoundResult& r : result.rounds)
    if (!r.spec.lookup && r.ran && r.point.line >= 0) last = &r;
  ASSERT_NE(last, nullptr);
  EXPECT_EQ(e->at, last->point.values);
  EXPECT_EQ(e->round, last->spec.name);
  EXPECT_EQ(e->models[2], sim::ActuatorModel::ideal);
  // The same point through `check` (its own code path from the stages up) gives the same envelope.
  const actuator::SeaParams sea{hz_to_rad_s(e->at[0]), e->at[1], e->at[2], e->at[3]};
  CheckOptions options;
  options.threshold_m = 1.0;
  const CheckResult check = run_check(config, sim::paper_actuators(sea, sea, config.sea_initial), options);
  const ActuatorEnvelope from_check = actuator_envelope(check.gaits);
  EXPECT_EQ(e->completed, check.n_gaits);
  for (int j = 0; j < 2; ++j) {
    const sim::JointUsage &u = e->envelope.max[j], &v = from_check.max[j];
    EXPECT_EQ(u.peak_spring_torque_nm, v.peak_spring_torque_nm);
    EXPECT_EQ(u.peak_motor_speed_rad_s, v.peak_motor_speed_rad_s);
    EXPECT_EQ(u.rms_spring_torque_nm, v.rms_spring_torque_nm);
    // Parametric: deflection = τs/Ks at every instant, so the peaks agree; RMS never exceeds the peak.
    EXPECT_NEAR(u.peak_deflection_rad, u.peak_spring_torque_nm / e->at[2], 1e-12 * u.peak_deflection_rad);
    EXPECT_LE(u.rms_spring_torque_nm, u.peak_spring_torque_nm);
    EXPECT_GT(u.peak_spring_torque_nm, 0.0);
  }
}

TEST(RequirementEnvelope, DoesNotDependOnTheThreads) {
  const StudyConfig config = test::small_paper_study(16, kEnvelopePoints);
  const StudyResult result = run_study(config);
  std::optional<RequirementEnvelope> one, two;
  const TrialExecutor executor({});
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = requirement_envelope(result, executor);
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = requirement_envelope(result, executor);
  }
  ASSERT_TRUE(one && two);
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(one->envelope.max[j].peak_motor_torque_nm, two->envelope.max[j].peak_motor_torque_nm);
    EXPECT_EQ(one->envelope.peak_motor_torque_gait[j], two->envelope.peak_motor_torque_gait[j]);
  }
}

// The study's last stage, journalled as the others: a resume takes the gaits' runs back from the journal (and
// runs nothing), and a run that does not ask for it has none.
TEST(RequirementEnvelope, IsAJournalledStageOfTheStudy) {
  const StudyConfig config = test::small_paper_study(24, kEnvelopePoints);
  test::MemoryStore store;
  RunOptions options;
  options.journal = &store;
  const StudyResult first = run_study(config, options);
  ASSERT_TRUE(first.requirement_envelope.has_value());
  EXPECT_EQ(store.chunks.count({"actuator envelope", 0, static_cast<long>(first.ok_ids.size())}), 1u);
  const long puts = store.puts;
  const StudyResult again = run_study(config, options);
  EXPECT_EQ(store.puts, puts) << "every chunk, the envelope's too, came from the journal";
  ASSERT_TRUE(again.requirement_envelope.has_value());
  for (int j = 0; j < 3; ++j) {
    const sim::JointUsage &u = first.requirement_envelope->envelope.max[j], &v = again.requirement_envelope->envelope.max[j];
    EXPECT_EQ(u.peak_motor_torque_nm, v.peak_motor_torque_nm);
    EXPECT_EQ(u.rms_spring_torque_nm, v.rms_spring_torque_nm);
    EXPECT_EQ(u.torque_speed_s, v.torque_speed_s);
  }
  EXPECT_EQ(first.requirement_envelope->completed, again.requirement_envelope->completed);
  options.journal = nullptr;
  options.requirement_envelope = false;
  EXPECT_FALSE(run_study(config, options).requirement_envelope.has_value());
}

TEST(RequirementEnvelope, AbsentWithIdealActuatorsInTheRounds) {
  StudyConfig config = test::small_paper_study(8, 2);
  config.ideal_actuators_in_rounds = true;
  EXPECT_FALSE(run_study(config).requirement_envelope.has_value());
}

}  // namespace
}  // namespace seareq::study
