// Rounds that sweep actuator and controller keys (issue 18 item 1, issue 14 item 5): the key is read from the
// config, applied at every point, cached by its value, refined and stated like a SEA parameter. Checked on a
// small study against runs made directly (PointTrials at the same point, outside the pipeline), so the
// frontier's crossing and the cache are compared with an independent computation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "seareq/core/error.hpp"
#include "seareq/io/config.hpp"
#include "seareq/io/config_schema.hpp"
#include "seareq/io/results.hpp"
#include "seareq/study/envelope.hpp"
#include "seareq/study/pipeline.hpp"

namespace seareq::io {
namespace {

// 24 gaits of the paper's box (8 ok at stage 3; 6 leave one), a parametric SEA at ankle and knee, and one round sweeping the knee's torque
// limit (per-joint tables) against ωn at the paper's round I fixed values.
std::string torque_study(const std::string& criterion, const std::string& torque_axis, const std::string& extra = "") {
  return "[sampling]\nn = 24\n[frontier]\nbootstrap_resamples = 0\n"
         "[actuator.ankle]\nmodel = \"parametric\"\n[actuator.knee]\nmodel = \"parametric\"\n" +
         extra +
         "[[rounds]]\nname = \"T\"\n"
         "x = { param = \"actuator.knee.peak_torque_nm\", " + torque_axis + " }\n"
         "y = { param = \"omega_n_hz\", min = 30.0, max = 60.0, points = 2 }\n"
         "fixed = { xi = 0.7, ks = 100.0, rho = 5.0 }\n"
         "criterion = " + criterion + "\n";
}

// The pooled RMSE (Eq. 11) at one point, run directly: the study's actuators with the knee's limit set.
double pooled_rmse_at(const study::StudyResult& r, double torque_nm, double omega_n_hz) {
  study::PointValues v = study::point_values(r.config, {omega_n_hz, 0.7, 100.0, 5.0});
  v[4] = torque_nm;
  const study::PointTrials trials(r.config, v);
  double sum = 0.0;
  for (std::size_t k = 0; k < r.outcomes.size(); ++k) {
    const study::SampleOutcome& o = r.outcomes[k];
    if (o.slip.status != slip::SlipStatus::ok || o.leg.status != sim::LegStatus::ok) continue;
    const double e = trials.run(o.id, o.params, o.slip, o.leg).rmse_m;
    sum += e * e;
  }
  return std::sqrt(sum / static_cast<double>(r.ok_ids.size()));
}

// The criterion "the pooled RMSE within threshold_m", written exactly.
std::string rmse_criterion(double threshold_m) {
  char text[96];
  std::snprintf(text, sizeof text, "{ kind = \"rmse_m\", value = %.17g }", threshold_m);
  return text;
}

// The first round's line along the swept key (v[4]) at ωn = 60 Hz; null when there is none.
const study::FrontierLine* key_line_at_60_hz(const study::StudyResult& r) {
  for (const study::FrontierLine& l : r.rounds[0].frontier)
    if (l.param == study::RoundParam(4) && l.fixed_value == 60.0) return &l;
  return nullptr;
}

// A scan in `step`s over the line's grid bracket, each point run directly (pooled_rmse_at): the last value that
// fails the threshold and the first that holds (the pooled RMSE falls as the key rises in these studies).
std::pair<double, double> scan_bracket(const study::StudyResult& r, const study::FrontierLine& line, double step,
                                       double threshold_m) {
  double fail = line.grid_failing, hold = line.grid_holding;
  for (double value = line.grid_failing; value <= line.grid_holding; value += step) {
    if (pooled_rmse_at(r, value, 60.0) <= threshold_m) {
      hold = value;
      break;
    }
    fail = value;
  }
  return {fail, hold};
}

// The InputError a config text raises, or "accepted".
std::string message(const std::string& text) {
  try {
    load_config_text(text, "t.toml");
  } catch (const InputError& e) {
    return std::string(e.what());
  }
  return std::string("accepted");
}

TEST(RoundKeys, TheKeyIsResolvedOnceWithItsDirectionAndUnit) {
  const study::StudyConfig c =
      load_config_text(torque_study("{ kind = \"rmse_m\", value = 0.01 }", "min = 1.0, max = 30.0, points = 3"), "t.toml");
  ASSERT_EQ(c.key_params.size(), 1u);
  EXPECT_EQ(c.key_params[0].path, "actuator.knee.peak_torque_nm");
  EXPECT_EQ(c.key_params[0].unit, "N·m");
  EXPECT_EQ(c.key_params[0].demanding, study::Demanding::higher);  // a stronger motor is harder to build
  EXPECT_EQ(c.rounds[0].x.param, study::RoundParam(4));
  EXPECT_EQ(c.rounds[0].fixed.size(), 3u);  // ξ, Ks, ρ: the SEA parameters not swept
  // The written config reads back the same round.
  const study::StudyConfig again = load_config_text(to_toml(c), "again.toml");
  EXPECT_EQ(to_toml(again), to_toml(c));
  EXPECT_EQ(again.key_params.size(), 1u);
}

TEST(RoundKeys, BadKeyAxesAreRejectedWithTheKeyNamed) {
  const std::string text = torque_study("{ kind = \"rmse_m\", value = 0.01 }", "min = 1.0, max = 30.0, points = 3");
  const auto swap = [](std::string s, const std::string& a, const std::string& b) {
    return s.replace(s.find(a), a.size(), b);
  };
  EXPECT_NE(message(swap(text, "actuator.knee.peak_torque_nm", "actuator.knee.nope")).find("rounds[0].x.param"),
            std::string::npos);
  EXPECT_NE(message(swap(text, "actuator.knee.peak_torque_nm", "actuator.knee.nope")).find("unknown parameter"),
            std::string::npos);
  // A joint table the config does not give: [actuator.all] stands for the knee here.
  const std::string all = swap(text, "[actuator.ankle]\nmodel = \"parametric\"\n[actuator.knee]", "[actuator.all]");
  EXPECT_NE(message(all).find("has no [actuator.knee] table"), std::string::npos) << message(all);
  // 0 means "no limit", the most capable: an axis stays above it.
  EXPECT_NE(message(swap(text, "min = 1.0", "min = 0.0")).find("rounds[0].x.min"), std::string::npos);
  // Three SEA parameters are fixed when one is swept with a key.
  EXPECT_NE(message(swap(text, "fixed = { xi = 0.7, ks = 100.0, rho = 5.0 }", "fixed = { xi = 0.7, ks = 100.0 }"))
                .find("exactly the 3 SEA parameters not swept"),
            std::string::npos);
}

TEST(RoundKeys, ATorqueLimitFarAboveThePeaksChangesNoRmseBitForBit) {
  // 10⁴ N·m against ideal peaks of a few tens: the limited trial is the unlimited one.
  const study::StudyConfig c = load_config_text(
      torque_study("{ kind = \"rmse_m\", value = 0.5 }", "min = 5000.0, max = 10000.0, points = 2"), "t.toml");
  const study::StudyResult r = study::run_study(c);
  ASSERT_TRUE(r.rounds[0].ran);
  ASSERT_FALSE(r.ok_ids.empty());
  for (const study::GridPoint& g : r.rounds[0].grid) {
    // The same point with no limit (the config's own value, 0: the paper's run_sea_leg path).
    const study::PointTrials unlimited(c, study::point_values(c, {g.values[0], g.values[1], g.values[2], g.values[3]}));
    std::size_t s = 0;
    for (const study::SampleOutcome& o : r.outcomes) {
      if (o.slip.status != slip::SlipStatus::ok || o.leg.status != sim::LegStatus::ok) continue;
      EXPECT_EQ(g.per_sample_rmse_m[s++], unlimited.run(o.id, o.params, o.slip, o.leg).rmse_m)
          << "torque " << g.values[4] << " N·m, ωn " << g.values[0] << " Hz, sample " << o.id;
    }
  }
}

TEST(RoundKeys, TheTorqueCrossingAgreesWithAFineScanRunDirectly) {
  const std::string axis = "min = 2.0, max = 40.0, points = 3";
  // The threshold halfway (geometrically) between the ωn = 60 Hz line's ends, so the line crosses.
  const study::StudyResult probe =
      study::run_study(load_config_text(torque_study("{ kind = \"rmse_m\", value = 0.5 }", axis), "t.toml"));
  const double weak = pooled_rmse_at(probe, 2.0, 60.0), strong = pooled_rmse_at(probe, 40.0, 60.0);
  ASSERT_GE(probe.ok_ids.size(), 4u);
  ASSERT_GT(weak, 1.5 * strong) << "a 2 N·m knee must track worse than a 40 N·m one";
  const double threshold = std::sqrt(weak * strong);
  const study::StudyResult r = study::run_study(load_config_text(torque_study(rmse_criterion(threshold), axis), "t.toml"));
  const study::RoundResult& round = r.rounds[0];
  const study::FrontierLine* line = key_line_at_60_hz(r);
  ASSERT_NE(line, nullptr);
  ASSERT_TRUE(line->refined()) << study::to_string(line->status);
  // A scan of 0.25 N·m steps over the bracket: the last step that fails and the first that holds enclose the
  // refined crossing.
  const auto [fail, hold] = scan_bracket(r, *line, 0.25, threshold);
  EXPECT_GE(line->crossing, fail);
  EXPECT_LE(line->crossing, hold);
  // The statement and requirements.json read it as a requirement "≥" in the key's unit.
  const std::string statement = requirement_statement(r);
  EXPECT_NE(statement.find("actuator.knee.peak_torque_nm ≥ "), std::string::npos) << statement;
  EXPECT_NE(statement.find(" N·m"), std::string::npos) << statement;
  const nlohmann::json j = requirements_json(r);
  ASSERT_TRUE(j["requirements"].contains("actuator.knee.peak_torque_nm")) << j["requirements"].dump();
  EXPECT_TRUE(j["requirements"]["actuator.knee.peak_torque_nm"].contains("min"));
  std::ostringstream csv;
  write_round_csv(csv, round, r.config);
  EXPECT_EQ(csv.str().rfind("omega_n_hz,xi,ks,rho,actuator.knee.peak_torque_nm,rmse_m,", 0), 0u) << csv.str();
}

// A control-rate requirement (issue 18 "Done means"): a round over the impedance controller's sample rate
// (zero-order hold, perfect sensors) against ωn, on the same small study. The controller rate is read
// through the same key table, so the torque-limit helpers above serve: v[4] is the rate here. ωn spans only
// 58–60 Hz, so the least demanding point of the frontier is on a rate line and the round states the rate.
std::string rate_study(const std::string& criterion, const std::string& rate_axis) {
  std::string t = torque_study(criterion, rate_axis, "[controller]\nrate_hz = 1000.0\n");
  const auto swap = [&t](const std::string& a, const std::string& b) { t.replace(t.find(a), a.size(), b); };
  swap("actuator.knee.peak_torque_nm", "controller.rate_hz");
  swap("min = 30.0, max = 60.0", "min = 58.0, max = 60.0");
  return t;
}

TEST(RoundKeys, TheControlRateCrossingAgreesWithAScanRunDirectly) {
  const std::string axis = "min = 250.0, max = 4000.0, points = 3";
  const study::StudyResult probe =
      study::run_study(load_config_text(rate_study("{ kind = \"rmse_m\", value = 0.5 }", axis), "t.toml"));
  ASSERT_EQ(probe.config.key_params.size(), 1u);
  EXPECT_EQ(probe.config.key_params[0].path, "controller.rate_hz");
  EXPECT_EQ(probe.config.key_params[0].unit, "Hz");
  EXPECT_EQ(probe.config.key_params[0].demanding, study::Demanding::higher);  // a faster controller
  // The ends of the ωn = 60 Hz line, and the continuous controller the rate converges to (an independent run:
  // rate 0 is the paper's continuous path, no sampling code at all).
  const double slow = pooled_rmse_at(probe, 250.0, 60.0), fast = pooled_rmse_at(probe, 4000.0, 60.0);
  const double continuous = pooled_rmse_at(probe, 0.0, 60.0);
  ASSERT_GT(slow, 1.5 * fast) << "a 250 Hz controller must track worse than a 4 kHz one";
  EXPECT_LT(std::abs(fast - continuous), 0.25 * (slow - continuous)) << "4 kHz must be near continuous";
  const double threshold = std::sqrt(slow * fast);
  const study::StudyResult r = study::run_study(load_config_text(rate_study(rmse_criterion(threshold), axis), "t.toml"));
  const study::FrontierLine* line = key_line_at_60_hz(r);
  ASSERT_NE(line, nullptr);
  ASSERT_TRUE(line->refined()) << study::to_string(line->status);
  // A scan of 10 Hz steps over the bracket: the last rate that fails and the first that holds enclose the
  // refined crossing.
  const auto [fail, hold] = scan_bracket(r, *line, 10.0, threshold);
  EXPECT_GE(line->crossing, fail);
  EXPECT_LE(line->crossing, hold);
  EXPECT_LT(hold - fail, 10.0 + 1e-9) << "the scan found no holding rate in the bracket";
  const std::string statement = requirement_statement(r);
  EXPECT_EQ(statement.rfind("controller.rate_hz ≥ ", 0), 0u) << statement;
  EXPECT_NE(statement.find(" Hz"), std::string::npos) << statement;
  const nlohmann::json j = requirements_json(r);
  ASSERT_TRUE(j["requirements"].contains("controller.rate_hz")) << j["requirements"].dump();
  EXPECT_TRUE(j["requirements"]["controller.rate_hz"].contains("min"));
}

// A round whose controller reads noisy, quantised sensors (issue 18 item 2: noise keyed by seed, sample, grid point
// and instant) gives the same study on one thread and two, bit for bit: every grid point's per-sample RMSEs,
// the refined crossings and requirements.json. The noise acts (the same round without it differs), so the
// comparison is not between two noiseless runs.
TEST(RoundKeys, ANoisyControllersRoundDoesNotDependOnTheThreadCount) {
  std::string text = rate_study("{ kind = \"rmse_m\", value = 0.0006 }", "min = 500.0, max = 4000.0, points = 3");
  const std::string sensors = "encoder_counts_per_rev = 16384.0\nangle_noise_rad = 2e-4\nvelocity_filter_hz = 300.0\n";
  text.replace(text.find("rate_hz = 1000.0\n"), 16, "rate_hz = 1000.0\n" + sensors);
  const study::StudyConfig config = load_config_text(text, "t.toml");
  study::RunOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const study::StudyResult a = study::run_study(config, one), b = study::run_study(config, two);
  ASSERT_EQ(a.rounds.size(), 1u);
  ASSERT_TRUE(a.rounds[0].ran);
  ASSERT_EQ(a.rounds[0].grid.size(), b.rounds[0].grid.size());
  for (std::size_t p = 0; p < a.rounds[0].grid.size(); ++p)
    EXPECT_EQ(a.rounds[0].grid[p].per_sample_rmse_m, b.rounds[0].grid[p].per_sample_rmse_m) << "point " << p;
  EXPECT_EQ(requirements_json(a).dump(), requirements_json(b).dump());
  std::string quiet = text;
  quiet.replace(quiet.find("angle_noise_rad = 2e-4"), 22, "angle_noise_rad = 0.0");
  const study::StudyResult c = study::run_study(load_config_text(quiet, "t.toml"), one);
  EXPECT_NE(c.rounds[0].grid.front().per_sample_rmse_m, a.rounds[0].grid.front().per_sample_rmse_m);
}

// The physical SEA's torque-loop keys are round axes too, each with its direction, and a swept value reaches the
// trial: at the config's own value the point runs as the unswept config bit for bit, at another it differs.
// Without noise (its stream is keyed by every value of the point, so it differs between the two configs); the
// torque noise's own value is then its "none", 0.
TEST(RoundKeys, APhysicalSeasTorqueLoopKeysAreSweptWithTheirDirections) {
  const std::string physical =
      "[sampling]\nn = 24\n[frontier]\nbootstrap_resamples = 0\n"
      "[actuator.all]\nmodel = \"physical\"\nrotor_inertia_kg_m2 = 1e-5\ngear_ratio = 100.0\n"
      "rotor_damping_nms_per_rad = 5e-5\nks_nm_per_rad = 100.0\nkp = 48.36106156533785\nkd = 0.2858849314766712\n"
      "ka = 1.0\nderivative_filter_hz = 2000.0\ntorque_loop_rate_hz = 4000.0\ndeflection_counts_per_rev = 65536.0\n";
  struct Case {
    const char* leaf;
    study::Demanding demanding;
    double other;  // a value the trial must feel
  };
  const std::vector<Case> cases{{"gear_ratio", study::Demanding::lower, 50.0},
                                {"kp", study::Demanding::higher, 10.0},
                                {"kd", study::Demanding::higher, 0.1},
                                {"ka", study::Demanding::higher, 3.0},
                                {"torque_loop_rate_hz", study::Demanding::higher, 1000.0},
                                {"deflection_counts_per_rev", study::Demanding::higher, 512.0},
                                {"torque_noise_nm", study::Demanding::lower, 1.0}};
  const study::StudyResult base =
      study::run_study(load_config_text(physical + "[[rounds]]\nname = \"I\"\n"
                                        "x = { param = \"omega_n_hz\", min = 30.0, max = 60.0, points = 2 }\n"
                                        "y = { param = \"xi\", min = 0.5, max = 1.0, points = 2 }\n"
                                        "fixed = { ks = 100.0, rho = 5.0 }\ncriterion = { kind = \"rmse_m\", value = 0.5 }\n",
                                        "base.toml"));
  ASSERT_GE(base.ok_ids.size(), 4u);
  const study::SampleOutcome* gait = nullptr;
  for (const study::SampleOutcome& o : base.outcomes)
    if (o.slip.status == slip::SlipStatus::ok && o.leg.status == sim::LegStatus::ok && gait == nullptr) gait = &o;
  const double unswept =
      study::PointTrials(base.config, study::point_values(base.config, {30.0, 0.5, 100.0, 5.0}))
          .run(gait->id, gait->params, gait->slip, gait->leg).rmse_m;
  for (const Case& k : cases) {
    const std::string path = std::string("actuator.all.") + k.leaf;
    const study::StudyConfig c = load_config_text(
        physical + "[[rounds]]\nname = \"K\"\nx = { param = \"" + path + "\", min = 0.01, max = 100.0, points = 2 }\n"
                   "y = { param = \"omega_n_hz\", min = 30.0, max = 60.0, points = 2 }\n"
                   "fixed = { xi = 0.5, ks = 100.0, rho = 5.0 }\ncriterion = { kind = \"rmse_m\", value = 0.5 }\n",
        "k.toml");
    ASSERT_EQ(c.key_params.size(), 1u) << path;
    EXPECT_EQ(c.key_params[0].demanding, k.demanding) << path;
    const double own = c.key_params[0].get(c);
    study::PointValues v = study::point_values(c, {30.0, 0.5, 100.0, 5.0});
    ASSERT_EQ(v[4], own) << path;
    const auto rmse_at = [&](double value) {
      v[4] = value;
      return study::PointTrials(c, v).run(gait->id, gait->params, gait->slip, gait->leg).rmse_m;
    };
    EXPECT_EQ(rmse_at(own), unswept) << path;
    EXPECT_NE(rmse_at(k.other), unswept) << path << " = " << k.other;
  }
}

// Keys a designer may try as an axis but that are not one say which key and why (issue 18): a joint table's Ks
// (parametric: the round's own "ks"; physical: no one direction is harder), its Eq. 10 values, and the
// controller's delay (a whole number of samples).
TEST(RoundKeys, KeysThatAreNotAxesSayWhy) {
  const std::string text = torque_study("{ kind = \"rmse_m\", value = 0.01 }", "min = 1.0, max = 30.0, points = 3");
  const auto with_axis = [&text](const std::string& path) {
    std::string s = text;
    const std::string a = "actuator.knee.peak_torque_nm";
    return s.replace(s.find(a), a.size(), path);
  };
  const struct {
    const char* path;
    const char* why;
  } cases[] = {{"actuator.all.ks_nm_per_rad", "neither direction is harder to build"},
               {"actuator.knee.ks_nm_per_rad", "for a parametric table sweep the round's own \"ks\""},
               {"actuator.knee.omega_n_hz", "sweep \"omega_n_hz\""},
               {"actuator.ankle.bandwidth_hz", "sweep \"omega_n_hz\""},
               {"actuator.ankle.rho_per_s", "sweep \"rho\""},
               {"controller.delay_samples", "a delay is a whole number of samples"}};
  for (const auto& c : cases) {
    const std::string m = message(with_axis(c.path));
    EXPECT_NE(m.find("rounds[0].x.param"), std::string::npos) << m;
    EXPECT_NE(m.find(c.path), std::string::npos) << m;
    EXPECT_NE(m.find(c.why), std::string::npos) << m;
    EXPECT_EQ(m.find("unknown parameter"), std::string::npos) << m;
  }
}

// controller.velocity_filter_hz is an axis, "higher" (less lag), in Hz: at the config's own corner a point runs
// as the unswept config bit for bit, at another corner the trial differs.
TEST(RoundKeys, TheVelocityFilterIsAnAxisThatReachesTheTrial) {
  const std::string controller = "[controller]\nrate_hz = 1000.0\nencoder_counts_per_rev = 16384.0\nvelocity_filter_hz = 200.0\n";
  std::string swept = torque_study("{ kind = \"rmse_m\", value = 0.5 }", "min = 50.0, max = 400.0, points = 2", controller);
  const std::string a = "actuator.knee.peak_torque_nm";
  swept.replace(swept.find(a), a.size(), "controller.velocity_filter_hz");
  const study::StudyConfig c = load_config_text(swept, "v.toml");
  ASSERT_EQ(c.key_params.size(), 1u);
  EXPECT_EQ(c.key_params[0].path, "controller.velocity_filter_hz");
  EXPECT_EQ(c.key_params[0].unit, "Hz");
  EXPECT_EQ(c.key_params[0].demanding, study::Demanding::higher);
  ASSERT_EQ(c.key_params[0].get(c), 200.0);
  const study::StudyResult base = study::run_study(load_config_text(
      "[sampling]\nn = 24\n[frontier]\nbootstrap_resamples = 0\n[actuator.ankle]\nmodel = \"parametric\"\n"
      "[actuator.knee]\nmodel = \"parametric\"\n" + controller +
          "[[rounds]]\nname = \"I\"\nx = { param = \"omega_n_hz\", min = 30.0, max = 60.0, points = 2 }\n"
          "y = { param = \"xi\", min = 0.7, max = 1.0, points = 2 }\nfixed = { ks = 100.0, rho = 5.0 }\n"
          "criterion = { kind = \"rmse_m\", value = 0.5 }\n",
      "base.toml"));
  const study::SampleOutcome* gait = nullptr;
  for (const study::SampleOutcome& o : base.outcomes)
    if (o.slip.status == slip::SlipStatus::ok && o.leg.status == sim::LegStatus::ok && gait == nullptr) gait = &o;
  ASSERT_NE(gait, nullptr);
  const double unswept = study::PointTrials(base.config, study::point_values(base.config, {30.0, 0.7, 100.0, 5.0}))
                             .run(gait->id, gait->params, gait->slip, gait->leg).rmse_m;
  study::PointValues v = study::point_values(c, {30.0, 0.7, 100.0, 5.0});
  const auto rmse_at = [&](double corner_hz) {
    v[4] = corner_hz;
    return study::PointTrials(c, v).run(gait->id, gait->params, gait->slip, gait->leg).rmse_m;
  };
  EXPECT_EQ(rmse_at(200.0), unswept);
  EXPECT_NE(rmse_at(20.0), unswept);
}

// examples/requirement-rounds.toml: a control-rate and a torque-limit round, each stated in its key's unit.
TEST(RoundKeys, TheRequirementRoundsExampleSweepsTheRateAndTheTorque) {
  const study::StudyConfig c = load_config_file(std::string(SEAREQ_TEST_DATA_DIR) + "/../../examples/requirement-rounds.toml");
  ASSERT_EQ(c.rounds.size(), 2u);
  ASSERT_EQ(c.key_params.size(), 2u);
  EXPECT_EQ(study::key_of(c, c.rounds[0].x.param), "controller.rate_hz");
  EXPECT_EQ(study::key_of(c, c.rounds[1].x.param), "actuator.knee.peak_torque_nm");
  for (const study::KeyParam& k : c.key_params) EXPECT_EQ(k.demanding, study::Demanding::higher) << k.path;
}

TEST(RoundKeys, TheCacheNeverServesAPointRunAtAnotherKeyValue) {
  // Round A runs ωn × ξ with no torque limit at the points round T runs with limits (ωn 30 and 60 Hz, ξ 0.7,
  // Ks 100, ρ 5): T after A must equal T alone, bit for bit.
  const std::string a = "[[rounds]]\nname = \"A\"\nx = { param = \"omega_n_hz\", min = 30.0, max = 60.0, points = 2 }\n"
                        "y = { param = \"xi\", min = 0.7, max = 1.0, points = 2 }\nfixed = { ks = 100.0, rho = 5.0 }\n"
                        "criterion = { kind = \"rmse_m\", value = 0.5 }\n";
  const std::string t = torque_study("{ kind = \"rmse_m\", value = 0.5 }", "min = 2.0, max = 10.0, points = 2");
  const std::string before_rounds = t.substr(0, t.find("[[rounds]]"));
  const study::StudyResult alone = study::run_study(load_config_text(t, "t.toml"));
  const study::StudyResult after = study::run_study(load_config_text(before_rounds + a + t.substr(t.find("[[rounds]]")), "t.toml"));
  ASSERT_EQ(after.rounds.size(), 2u);
  const study::RoundResult& x = alone.rounds[0];
  const study::RoundResult& y = after.rounds[1];
  ASSERT_EQ(x.grid.size(), y.grid.size());
  for (std::size_t p = 0; p < x.grid.size(); ++p) EXPECT_EQ(x.grid[p].per_sample_rmse_m, y.grid[p].per_sample_rmse_m);
  // And a limit of 2 N·m does change the RMSE (else this test could not fail).
  EXPECT_NE(y.grid[0].per_sample_rmse_m, after.rounds[0].grid[0].per_sample_rmse_m);
}

// A leg-design round re-runs stages 2–3 and the repeated round per leg: at the paper's own lengths it gives the
// study's own reachable fraction and round I bound, bit for bit; a different leg reaches a different set.
TEST(RoundKeys, ALegDesignRoundAtThePapersLegReproducesTheStudy) {
  const std::string text =
      "[sampling]\nn = 12\n[frontier]\nbootstrap_resamples = 0\n"
      "[[rounds]]\nname = \"I\"\nx = { param = \"omega_n_hz\", min = 10.0, max = 60.0, points = 3 }\n"
      "y = { param = \"xi\", min = 0.3, max = 1.0, points = 3 }\nfixed = { ks = 100.0, rho = 5.0 }\n"
      "[[rounds]]\nname = \"legs\"\nx = { param = \"robot.links[2].length_m\", min = 0.15, max = 0.25, points = 2 }\n"
      "y = { param = \"robot.links[0].length_m\", min = 0.15, max = 0.25, points = 2 }\nrepeat = \"I\"\n";
  const study::StudyConfig c = load_config_text(text, "t.toml");
  EXPECT_TRUE(study::is_design_round(c, c.rounds[1]));
  const study::StudyResult r = study::run_study(c);
  const study::RoundResult& legs = r.rounds[1];
  ASSERT_TRUE(legs.design);
  ASSERT_EQ(legs.design_points.size(), 4u);
  const study::DesignPoint& paper = legs.design_points[3];  // thigh 0.25 m, foot 0.25 m: the paper's leg
  EXPECT_EQ(legs.grid[3].values[4], 0.25);
  EXPECT_EQ(legs.grid[3].values[5], 0.25);
  EXPECT_EQ(paper.n_ok, static_cast<int>(r.ok_ids.size()));
  EXPECT_EQ(paper.envelopes.max.peak_torque_nm, r.envelopes.max.peak_torque_nm);
  const study::RoundResult& one = r.rounds[0];
  ASSERT_GE(one.point.line, 0);
  const study::FrontierLine& line = one.frontier[static_cast<std::size_t>(one.point.line)];
  ASSERT_TRUE(line.refined());
  EXPECT_EQ(paper.repeat_bound, line.crossing);
  EXPECT_EQ(paper.repeat_param, "omega_n_hz");
  // A 0.15 m foot under a 0.15 m thigh folds less for the same stance: more gaits are reached.
  EXPECT_GT(legs.design_points[0].n_ok, paper.n_ok);
  std::ostringstream csv;
  write_round_csv(csv, legs, r.config);
  EXPECT_NE(csv.str().find("reachable_fraction"), std::string::npos);
  EXPECT_EQ(study_status(r), "ok");  // a design round sets no requirement and is no failure
}

// A leg-design point takes the study's Shooting K result for a gait whose SLIP touchdown is the study's bit for bit
// (RunOptions::slip_from): a point that changes only a segment reuses every gait, one that changes the body mass
// (the SLIP's mass) none. Either way its stages 2–3 equal, to the bit, a run that searches every stiffness anew.
TEST(RoundKeys, ALegDesignPointReusesShootingKOnlyForTheSameSlipBitForBit) {
  const std::string text =
      "[sampling]\nn = 12\n"
      "[[rounds]]\nname = \"legs\"\nx = { param = \"robot.links[2].length_m\", min = 0.2, max = 0.3, points = 2 }\n"
      "y = { param = \"robot.body_mass_kg\", min = 3.0, max = 4.0, points = 2 }\n";
  const study::StudyConfig c = load_config_text(text, "t.toml");
  ASSERT_EQ(c.leg.chain.body_mass_kg, 3.0);  // the y axis starts at the study's own body mass
  const study::StudyResult r = study::run_study(c);
  EXPECT_EQ(r.slip_reused, 0);  // the study itself has nothing to reuse
  const study::RoundResult& legs = r.rounds[0];
  ASSERT_EQ(legs.design_points.size(), 4u);
  study::StudyConfig stages = c;
  stages.rounds.clear();
  for (std::size_t p = 0; p < 4; ++p) {
    SCOPED_TRACE(p);
    const study::StudyConfig leg = study::with_keys_at(stages, legs.grid[p].values);
    study::RunOptions searched;
    searched.samples = &r.samples;
    const study::StudyResult fresh = study::run_study(leg, searched);
    study::RunOptions reusing = searched;
    reusing.slip_from = &r;
    const study::StudyResult reused = study::run_study(leg, reusing);
    const bool same_body = legs.grid[p].values[5] == 3.0;  // x-major: points 0 and 2 keep 3 kg
    EXPECT_EQ(reused.slip_reused, same_body ? 12 : 0);
    EXPECT_EQ(legs.design_points[p].slip_reused, reused.slip_reused);
    EXPECT_EQ(fresh.slip_reused, 0);
    for (std::size_t k = 0; k < fresh.outcomes.size(); ++k) {
      const slip::SlipRecord &a = fresh.outcomes[k].slip, &b = reused.outcomes[k].slip;
      EXPECT_EQ(a.status, b.status);
      EXPECT_EQ(a.k_opt_n_per_m, b.k_opt_n_per_m);
      EXPECT_EQ(a.stance_time_s, b.stance_time_s);
      EXPECT_EQ(a.r_min_m, b.r_min_m);
      EXPECT_EQ(a.liftoff.theta_rad, b.liftoff.theta_rad);
      EXPECT_EQ(a.symmetry_error, b.symmetry_error);
      EXPECT_EQ(fresh.outcomes[k].leg.status, reused.outcomes[k].leg.status);
      EXPECT_EQ(fresh.outcomes[k].leg.envelope.peak_torque_nm, reused.outcomes[k].leg.envelope.peak_torque_nm);
    }
    // And the design round's own point is that run.
    EXPECT_EQ(legs.design_points[p].n_slip_ok, fresh.slip_counts.contains("ok") ? fresh.slip_counts.at("ok") : 0);
    EXPECT_EQ(legs.design_points[p].n_ok, static_cast<int>(fresh.ok_ids.size()));
    EXPECT_EQ(legs.design_points[p].envelopes.max.peak_torque_nm, fresh.envelopes.max.peak_torque_nm);
    EXPECT_EQ(legs.design_points[p].envelopes.max.peak_speed_rad_s, fresh.envelopes.max.peak_speed_rad_s);
  }
  // A heavier body changes the SLIP: its stiffness is searched again and differs.
  study::RunOptions searched;
  searched.samples = &r.samples;
  const study::StudyResult heavier = study::run_study(study::with_keys_at(stages, legs.grid[1].values), searched);
  const std::size_t first = static_cast<std::size_t>(r.ok_ids.at(0) - 1);
  ASSERT_EQ(heavier.outcomes[first].slip.status, slip::SlipStatus::ok);
  EXPECT_NE(heavier.outcomes[first].slip.k_opt_n_per_m, r.outcomes[first].slip.k_opt_n_per_m);
}

// A leg-design round over the coupled rule's λ compares posture rules: the terminal states each rule's
// reachable fraction at each value of the other axis, and each equals a study run with that rule alone; λ = 1 is
// the pantograph's shape, so its fraction is the pantograph study's.
TEST(RoundKeys, ALegDesignRoundOverPostureRulesStatesEachRulesReachableFraction) {
  const std::string rules =
      "[sampling]\nn = 12\n[robot]\nposture = \"coupled\"\nankle_knee_ratio = 1.0\n"
      "[[rounds]]\nname = \"rules\"\nx = { param = \"robot.ankle_knee_ratio\", min = -0.5, max = 1.0, points = 2 }\n"
      "y = { param = \"robot.min_fold_deg\", min = 10.0, max = 20.0, points = 2 }\n";
  const study::StudyResult r = study::run_study(load_config_text(rules, "t.toml"));
  std::ostringstream summary;
  print_summary(summary, r, 0.0);
  const std::string text = summary.str();
  EXPECT_EQ(text.find("threshold"), std::string::npos) << text;  // legs, not SEA points
  EXPECT_NE(text.find("round rules (leg design): 2 x 2 legs over robot.ankle_knee_ratio and robot.min_fold_deg"),
            std::string::npos) << text;
  EXPECT_NE(text.find("reachable fraction per posture rule (coupled, θ_ankle = −λ θ_knee), at robot.min_fold_deg = 10, 20:"),
            std::string::npos) << text;
  // Each rule alone, as its own study on the same gaits.
  const auto fraction_of = [](const std::string& robot) {
    const study::StudyResult alone = study::run_study(load_config_text("[sampling]\nn = 12\n[robot]\n" + robot, "a.toml"));
    return static_cast<double>(alone.ok_ids.size()) / 12.0;
  };
  const auto percent = [](double f) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3g %%", 100.0 * f);
    return std::string(b);
  };
  const double curled10 = fraction_of("posture = \"coupled\"\nankle_knee_ratio = -0.5\nmin_fold_deg = 10.0\n");
  const double curled20 = fraction_of("posture = \"coupled\"\nankle_knee_ratio = -0.5\nmin_fold_deg = 20.0\n");
  const double panto10 = fraction_of("posture = \"pantograph\"\nmin_fold_deg = 10.0\n");
  const double panto20 = fraction_of("posture = \"pantograph\"\nmin_fold_deg = 20.0\n");
  EXPECT_NE(text.find("    λ = -0.5: " + percent(curled10) + ", " + percent(curled20) + "\n"), std::string::npos) << text;
  EXPECT_NE(text.find("    λ = 1 (the pantograph's shape): " + percent(panto10) + ", " + percent(panto20) + "\n"),
            std::string::npos) << text;
  EXPECT_EQ(r.rounds[0].design_points[2].reachable_fraction, panto10);  // x-major: λ = 1, 10°
  // The curled leg reaches shorter (docs/method.md: r_min 0.1518 m at λ = −0.5 against 0.2575 m): more gaits.
  EXPECT_GT(curled10, panto10);
}

}  // namespace
}  // namespace seareq::io
