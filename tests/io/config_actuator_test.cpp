// The [actuator.*] tables and [controller]'s sampling keys of the study config (config_keys_actuator.cpp): the
// default is the paper's "same Eq. 10 SEA at knee and ankle", tables round-trip through the writer, errors name
// the key, and the actuator file reads the same keys to the same actuators.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "seareq/core/error.hpp"
#include "seareq/io/actuator_file.hpp"
#include "seareq/io/config.hpp"
#include "seareq/io/config_schema.hpp"

namespace seareq::io {
namespace {

std::string actuator_config_error(const std::string& text) {
  try {
    load_config_text(text, "s.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigActuators, TheDefaultIsTheParametricSeaAtKneeAndAnkle) {
  const study::StudyConfig c = study::paper_study();
  EXPECT_FALSE(c.actuators.per_joint);
  EXPECT_EQ(c.actuators.joints[0].model, sim::ActuatorModel::parametric);
  EXPECT_EQ(c.actuators.joints[1].model, sim::ActuatorModel::parametric);
  EXPECT_EQ(c.actuators.joints[2].model, sim::ActuatorModel::ideal);
  EXPECT_TRUE(study::paper_like(c.actuators, c.controller_sampling));
  const std::string text = to_toml(c);
  EXPECT_NE(text.find("[actuator.all]\nmodel = \"parametric\"\n\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("[actuator.knee]"), std::string::npos);
  EXPECT_NE(text.find("\nrate_hz = 0.0\n"), std::string::npos);  // continuous
  EXPECT_EQ(text.find("[actuator.hip]"), std::string::npos);   // ideal: absent
  EXPECT_EQ(get(c, "actuator.all.model"), ConfigValue{std::string("parametric")});
}

TEST(ConfigActuators, PerJointTablesAndTheControllerRoundTrip) {
  const std::string text =
      "[controller]\nrate_hz = 1000.0\ndelay_samples = 1\nencoder_counts_per_rev = 4096.0\n"
      "[actuator.ankle]\nmodel = \"parametric\"\npeak_torque_nm = 30.0\n"
      "[actuator.knee]\nmodel = \"physical\"\nrotor_inertia_kg_m2 = 1e-5\ngear_ratio = 100.0\n"
      "rotor_damping_nms_per_rad = 0.0\nks_nm_per_rad = 100.0\nkp = 48.0\nkd = 0.28\nka = 1.0\n"
      "derivative_filter_hz = 2000.0\npeak_torque_nm = 20.0\nno_load_speed_rad_s = 12.0\n";
  const study::StudyConfig c = load_config_text(text, "s.toml");
  EXPECT_TRUE(c.actuators.per_joint);
  EXPECT_EQ(c.controller_sampling.rate_hz, 1000.0);
  EXPECT_EQ(c.controller_sampling.delay_samples, 1);
  EXPECT_EQ(c.actuators.joints[0].limits.peak_torque_nm, 30.0);
  EXPECT_FALSE(c.actuators.joints[0].xi.has_value());  // the rounds give it
  EXPECT_EQ(c.actuators.joints[1].model, sim::ActuatorModel::physical);
  EXPECT_EQ(c.actuators.joints[1].rotor_damping_nms_per_rad, 0.0);
  EXPECT_FALSE(study::paper_like(c.actuators, c.controller_sampling));
  const std::string written = to_toml(c);
  EXPECT_EQ(written.find("[actuator.all]"), std::string::npos) << written;
  const study::StudyConfig again = load_config_text(written, "w.toml");
  EXPECT_EQ(to_toml(again), written);
  const sim::ActuatorSet set = study::actuators_at(again, {35.0, 0.65, 100.0, 5.0});
  EXPECT_EQ(set.joints[0].parametric.sea.xi, 0.65);  // the round's value where the table sets none
  EXPECT_EQ(set.joints[0].parametric.limits.peak_torque_nm, 30.0);
  EXPECT_DOUBLE_EQ(set.joints[1].physical.sea.jm_kg_m2, 0.1);  // N² Jr
  EXPECT_EQ(set.joints[2].model, sim::ActuatorModel::ideal);
}

TEST(ConfigActuators, AGivenEq10ValueStaysWhateverTheRound) {
  const study::StudyConfig c =
      load_config_text("[actuator.all]\nmodel = \"parametric\"\nxi = 0.5\nbandwidth_hz = 60\n", "s.toml");
  const sim::ActuatorSet set = study::actuators_at(c, {35.0, 0.9, 80.0, 5.0});
  EXPECT_EQ(set.joints[1].parametric.sea.xi, 0.5);
  EXPECT_EQ(set.joints[1].parametric.sea.ks_nm_per_rad, 80.0);
  EXPECT_NEAR(actuator::torque_bandwidth_hz(set.joints[1].parametric.sea), 60.0, 1e-9);
}

TEST(ConfigActuators, ErrorsNameTheKeyAndWhatIsAllowed) {
  EXPECT_EQ(actuator_config_error("[actuator.all]\nmodel = \"ideal\"\nxi = 1\n"),
            "s.toml:3:6: key 'actuator.all.xi': unknown key for this model; expected one of model");
  EXPECT_EQ(actuator_config_error("[actuator.knee]\nmodel = \"ideal\"\n"),
            "s.toml:1:1: key 'actuator.ankle': missing; expected a table [actuator.ankle] (or one [actuator.all])");
  EXPECT_NE(actuator_config_error("[actuator.all]\nmodel = \"ideal\"\n[actuator.knee]\nmodel = \"ideal\"\n")
                .find("key 'actuator.knee': given with [actuator.all]"),
            std::string::npos);
  EXPECT_NE(actuator_config_error("[actuator.all]\nxi = 0.5\n").find("key 'actuator.all.model': missing"), std::string::npos);
  const std::string physical = actuator_config_error("[actuator.all]\nmodel = \"physical\"\nkp = 1\n");
  EXPECT_NE(physical.find("key 'actuator.all.gear_ratio': missing; expected a value for the physical model"),
            std::string::npos) << physical;
  EXPECT_EQ(actuator_config_error("[controller]\nangle_noise_rad = 1e-4\n"),
            "s.toml:1:1: key 'controller.rate_hz': 0 is not allowed; expected a rate > 0 when sensors or a delay "
            "are given");
  EXPECT_EQ(actuator_config_error("[controller]\nrate_hz = -1\n"),
            "s.toml:2:11: key 'controller.rate_hz': -1 is out of range; expected a finite number >= 0 and <= 1e+05");
  EXPECT_NE(actuator_config_error("[actuator.all]\nmodel = \"parametric\"\nno_load_speed_rad_s = 10\n")
                .find("key 'actuator.all.no_load_speed_rad_s': 10 is not allowed; expected 0 unless peak_torque_nm"),
            std::string::npos);
  EXPECT_NE(actuator_config_error("[actuator.all]\nmodel = \"physical\"\nderivative_filter_hz = -inf\n")
                .find("key 'actuator.all.derivative_filter_hz': -inf is out of range; expected a number > 0, or inf"),
            std::string::npos);
}

// A round over actuator keys whose grid holds a point where the actuators do not validate (Jm = N² Jr = 0 at
// the least corner) was accepted by `seareq config` and refused by `run` when it got there, naming the model's
// 'actuator.all.jm_kg_m2' at no location. It is refused at load, naming the round's axis and the point.
TEST(ConfigActuators, ARoundWhosePointGivesActuatorsThatDoNotValidateIsRefusedAtLoad) {
  const std::string physical =
      "[actuator.all]\nmodel = \"physical\"\nrotor_inertia_kg_m2 = 1e-5\ngear_ratio = 100.0\n"
      "rotor_damping_nms_per_rad = 5e-5\nks_nm_per_rad = 100.0\nkp = 48.36\nkd = 0.2858\nka = 1.0\n";
  const auto round = [](const std::string& gear_min) {
    return "[[rounds]]\nname = \"g\"\nx = { param = \"actuator.all.gear_ratio\", min = " + gear_min +
           ", max = 100.0, points = 2 }\ny = { param = \"actuator.all.rotor_inertia_kg_m2\", min = 1e-300, max = 1e-5, "
           "points = 2 }\nfixed = { omega_n_hz = 30.0, xi = 0.5, ks = 100.0, rho = 5.0 }\n"
           "criterion = { kind = \"rmse_m\", value = 0.0008 }\n";
  };
  EXPECT_EQ(actuator_config_error(physical + round("1.0")), "");
  const std::string bad = actuator_config_error(physical + round("1e-300"));
  EXPECT_NE(bad.find("key 'rounds[0].x': actuator.all.gear_ratio = 1e-300, actuator.all.rotor_inertia_kg_m2 = 1e-300 "
                     "is not allowed"),
            std::string::npos) << bad;
  EXPECT_EQ(bad.rfind("s.toml:", 0), 0u) << bad;
  EXPECT_EQ(bad.find('\n'), std::string::npos) << bad;
}

// A sensor swept as a round's axis needs a sampled controller (or torque loop), also when the round takes some of
// its values from an earlier round: refused at load, at the axis, in one line, before any stage runs (these
// rounds once ran stages 1–3 and round I and then failed with no location).
TEST(ConfigActuators, ASensorAxisWithoutARateIsRefusedAtLoadEvenAfterAnEarlierRound) {
  const std::string first =
      "[[rounds]]\nname = \"I\"\nx = { param = \"omega_n_hz\", min = 10.0, max = 60.0, points = 3 }\n"
      "y = { param = \"xi\", min = 0.3, max = 1.0, points = 2 }\nfixed = { ks = 100.0, rho = 5.0 }\n"
      "criterion = { kind = \"reduction_min\", value = 0.9 }\n";
  const auto sensor_round = [](const std::string& x, const std::string& fixed_xi, const std::string& y) {
    return "[[rounds]]\nname = \"S\"\nx = { param = " + x + " }\ny = { param = " + y + " }\nfixed = { xi = " +
           fixed_xi + ", ks = 100.0, rho = 5.0 }\ncriterion = { kind = \"rmse_m\", value = 0.001 }\n";
  };
  const std::string parametric = "[actuator.all]\nmodel = \"parametric\"\n";
  const std::string omega = "\"omega_n_hz\", min = 30.0, max = 60.0, points = 2";
  const auto axis = [](const std::string& key, const std::string& range) { return "\"" + key + "\", " + range; };
  for (const std::string& key : {axis("controller.angle_noise_rad", "min = 1e-5, max = 1e-3, points = 3"),
                                 axis("controller.encoder_counts_per_rev", "min = 1024.0, max = 65536.0, points = 3"),
                                 axis("controller.velocity_filter_hz", "min = 50.0, max = 500.0, points = 3")}) {
    for (const std::string& xi : {std::string("0.7"), std::string("\"I\"")}) {
      const std::string text = parametric + first + sensor_round(key, xi, omega);
      const std::string bad = actuator_config_error(text);
      EXPECT_EQ(bad.rfind("s.toml:11:5: key 'rounds[1].x': ", 0), 0u) << bad;
      EXPECT_NE(bad.find("controller.rate_hz: 0 is not allowed"), std::string::npos) << bad;
      EXPECT_EQ(bad.find('\n'), std::string::npos) << bad;
      EXPECT_EQ(xi == "0.7", bad.find("stand-in") == std::string::npos) << bad;
      // With a sampled controller, or with the rate as the other axis, the same round is accepted.
      EXPECT_EQ(actuator_config_error("[controller]\nrate_hz = 1000.0\n" + text), "");
      EXPECT_EQ(actuator_config_error(parametric + first +
                                      sensor_round(key, xi + ", omega_n_hz = 50.0", "\"controller.rate_hz\", min = 500.0, max = 2000.0, points = 2")),
                "");
    }
  }
  // The physical torque loop's sensors need its rate; here the axis' least end comes from round I (a stand-in: its
  // other end) and the SEA values the round fixes are unused by a physical table.
  const std::string physical =
      "[actuator.all]\nmodel = \"physical\"\nrotor_inertia_kg_m2 = 1e-5\ngear_ratio = 100.0\n"
      "rotor_damping_nms_per_rad = 5e-5\nks_nm_per_rad = 100.0\nkp = 48.36\nkd = 0.2858\nka = 1.0\n";
  const std::string counts = axis("actuator.all.deflection_counts_per_rev", "min = \"I\", max = 65536.0, points = 3");
  const std::string bad = actuator_config_error(physical + first + sensor_round(counts, "\"I\"", omega));
  EXPECT_NE(bad.find(":5: key 'rounds[1].x': "), std::string::npos) << bad;
  EXPECT_NE(bad.find("actuator.all.torque_loop_rate_hz: 0 is not allowed"), std::string::npos) << bad;
  EXPECT_NE(bad.find("stand-in"), std::string::npos) << bad;
  EXPECT_EQ(actuator_config_error(physical + "torque_loop_rate_hz = 4000.0\n" + first + sensor_round(counts, "\"I\"", omega)),
            "");
  // Both ends from an earlier round that swept the same key against the rate: the earlier round's literal end
  // stands in, and the continuous controller of the later round is refused.
  const std::string encoder_vs_rate =
      "[[rounds]]\nname = \"E\"\nx = { param = \"controller.encoder_counts_per_rev\", min = 1024.0, max = 65536.0, "
      "points = 3 }\ny = { param = \"controller.rate_hz\", min = 500.0, max = 2000.0, points = 2 }\n"
      "fixed = { omega_n_hz = 50.0, xi = 0.7, ks = 100.0, rho = 5.0 }\ncriterion = { kind = \"rmse_m\", value = 0.001 }\n";
  const std::string from_e = axis("controller.encoder_counts_per_rev", "min = \"E\", max = \"E\", points = 3");
  const std::string chained = actuator_config_error(parametric + encoder_vs_rate + sensor_round(from_e, "0.7", omega));
  EXPECT_NE(chained.find(":5: key 'rounds[1].x': controller.encoder_counts_per_rev = 65536"), std::string::npos)
      << chained;
  EXPECT_NE(chained.find("controller.rate_hz: 0 is not allowed"), std::string::npos) << chained;
  EXPECT_EQ(actuator_config_error("[controller]\nrate_hz = 1000.0\n" + parametric + encoder_vs_rate +
                                  sensor_round(from_e, "0.7", omega)),
            "");
}

TEST(ConfigActuators, KeyPathSetChecksTheTables) {
  study::StudyConfig c = study::paper_study();
  set(c, "actuator.all.peak_torque_nm", 40.0);
  EXPECT_EQ(c.actuators.joints[0].limits.peak_torque_nm, 40.0);
  EXPECT_EQ(c.actuators.joints[1].limits.peak_torque_nm, 40.0);
  EXPECT_THROW(set(c, "actuator.all.model", std::string("physical")), InputError);  // gains missing
  EXPECT_EQ(c.actuators.joints[1].model, sim::ActuatorModel::parametric);          // unchanged
  set(c, "controller.rate_hz", 500.0);
  EXPECT_EQ(c.controller_sampling.rate_hz, 500.0);
}

// One definition of every key: each example actuator file, its tables prefixed with "actuator.", is a study
// config whose tables build the same actuators.
TEST(ConfigActuators, TheActuatorFileReadsTheSameKeys) {
  const std::filesystem::path dir = std::filesystem::path(SEAREQ_TEST_DATA_DIR) / ".." / ".." / "examples" / "actuators";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    SCOPED_TRACE(entry.path().string());
    std::ifstream in(entry.path());
    std::ostringstream text;
    text << in.rdbuf();
    std::string config;
    std::istringstream lines(text.str());
    for (std::string line; std::getline(lines, line);) {
      if (line.starts_with("[") && line != "[controller]") line = "[actuator." + line.substr(1);
      config += line + "\n";
    }
    const study::StudyConfig c = load_config_text(config, "c.toml");
    const sim::ActuatorSet from_config = study::fixed_actuators(c.actuators, c.controller_sampling);
    const sim::ActuatorSet from_file = load_actuator_file(entry.path());
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(from_config.joints[j].model, from_file.joints[j].model);
      EXPECT_EQ(from_config.joints[j].parametric.sea.omega_n_rad_s, from_file.joints[j].parametric.sea.omega_n_rad_s);
      EXPECT_EQ(from_config.joints[j].physical.sea.jm_kg_m2, from_file.joints[j].physical.sea.jm_kg_m2);
      EXPECT_EQ(from_config.joints[j].limits().peak_torque_nm, from_file.joints[j].limits().peak_torque_nm);
    }
    EXPECT_EQ(from_config.controller.rate_hz, from_file.controller.rate_hz);
  }
}

}  // namespace
}  // namespace seareq::io
