// The actuator file of `seareq check` (io/actuator_file.hpp): tables, models, units, and positioned errors.
#include "seareq/io/actuator_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "seareq/core/error.hpp"
#include "seareq/core/units.hpp"

namespace seareq::io {
namespace {

// The message of the InputError the text raises ("" when it loads).
std::string actuator_file_error(const std::string& text) {
  try {
    load_actuator_text(text, "act.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ActuatorFile, AllTableSetsKneeAndAnkleAndLeavesTheHipIdeal) {
  const sim::ActuatorSet set = load_actuator_text(
      "[all]\nmodel = \"parametric\"\nomega_n_hz = 35.0\nxi = 0.65\nks_nm_per_rad = 100\nrho_per_s = 5\n", "a.toml");
  for (int j = 0; j < 2; ++j) {
    ASSERT_EQ(set.joints[j].model, sim::ActuatorModel::parametric);
    EXPECT_EQ(set.joints[j].parametric.sea.omega_n_rad_s, hz_to_rad_s(35.0));
    EXPECT_EQ(set.joints[j].parametric.sea.xi, 0.65);
    EXPECT_EQ(set.joints[j].parametric.sea.ks_nm_per_rad, 100.0);
    EXPECT_EQ(set.joints[j].parametric.sea.rho_per_s, 5.0);
    EXPECT_EQ(set.joints[j].parametric.limits.peak_torque_nm, 0.0);
  }
  EXPECT_EQ(set.joints[2].model, sim::ActuatorModel::ideal);
}

TEST(ActuatorFile, BandwidthIsConvertedWithOmegaOfXi) {
  const sim::ActuatorSet set = load_actuator_text(
      "[all]\nmodel = \"parametric\"\nbandwidth_hz = 60.0\nxi = 0.65\nks_nm_per_rad = 100\nrho_per_s = 5\n", "a.toml");
  EXPECT_NEAR(actuator::torque_bandwidth_hz(set.joints[1].parametric.sea), 60.0, 1e-12);
  EXPECT_NEAR(set.joints[1].parametric.sea.omega_n_rad_s, hz_to_rad_s(60.0 / 1.986), 0.1);  // Ω(0.65) = 1.986 to 4 digits
}

TEST(ActuatorFile, PhysicalReflectsTheRotorAndReadsLimitsAndFilter) {
  const sim::ActuatorSet set = load_actuator_text(
      "[knee]\nmodel = \"physical\"\nrotor_inertia_kg_m2 = 1e-5\ngear_ratio = 100\nrotor_damping_nms_per_rad = 5e-5\n"
      "ks_nm_per_rad = 100\nkp = 48\nkd = 0.28\nka = 1\nderivative_filter_hz = 2000\npeak_torque_nm = 20\n"
      "no_load_speed_rad_s = 12\nmax_deflection_rad = 0.2\n"
      "[ankle]\nmodel = \"ideal\"\n[hip]\nmodel = \"ideal\"\n",
      "a.toml");
  const sim::JointActuator& knee = set.joints[1];
  ASSERT_EQ(knee.model, sim::ActuatorModel::physical);
  EXPECT_DOUBLE_EQ(knee.physical.sea.jm_kg_m2, 0.1);
  EXPECT_DOUBLE_EQ(knee.physical.sea.bm_nms_per_rad, 0.5);
  EXPECT_EQ(knee.physical.derivative_filter_hz, 2000.0);
  EXPECT_EQ(knee.physical.limits.peak_torque_nm, 20.0);
  EXPECT_EQ(knee.physical.limits.no_load_speed_rad_s, 12.0);
  EXPECT_EQ(knee.physical.limits.max_deflection_rad, 0.2);
  EXPECT_EQ(set.joints[0].model, sim::ActuatorModel::ideal);
}

TEST(ActuatorFile, AbsentFilterIsNoFilterAndInfIsAccepted) {
  const std::string body = "model = \"physical\"\nrotor_inertia_kg_m2 = 1e-5\ngear_ratio = 100\n"
                           "rotor_damping_nms_per_rad = 0\nks_nm_per_rad = 100\nkp = 48\nkd = 0.28\nka = 1\n";
  EXPECT_TRUE(std::isinf(load_actuator_text("[all]\n" + body, "a").joints[0].physical.derivative_filter_hz));
  EXPECT_TRUE(std::isinf(
      load_actuator_text("[all]\n" + body + "derivative_filter_hz = inf\n", "a").joints[0].physical.derivative_filter_hz));
}

TEST(ActuatorFile, ControllerTableSetsTheSampledController) {
  const std::string all = "[all]\nmodel = \"ideal\"\n";
  const sim::ActuatorSet set = load_actuator_text(
      all + "[controller]\nrate_hz = 1000\ndelay_samples = 2\nencoder_counts_per_rev = 4096\n"
            "angle_noise_rad = 1e-4\nvelocity_filter_hz = 200\n",
      "a.toml");
  EXPECT_EQ(set.controller.rate_hz, 1000.0);
  EXPECT_EQ(set.controller.delay_samples, 2);
  EXPECT_EQ(set.controller.sensors.encoder_counts_per_rev, 4096.0);
  EXPECT_EQ(set.controller.sensors.angle_noise_rad, 1e-4);
  EXPECT_EQ(set.controller.sensors.velocity_filter_hz, 200.0);
  EXPECT_EQ(actuator_file_error(all + "[controller]\nangle_noise_rad = 1e-4\n"),
            "act.toml:3:1: key 'controller.rate_hz': 0 is not allowed; expected a rate > 0 when sensors or a delay "
            "are given");
  EXPECT_NE(actuator_file_error(all + "[controller]\nrate_hz = 1000\ndelay_samples = 1.5\n").find("controller.delay_samples"),
            std::string::npos);
}

TEST(ActuatorFile, ErrorsNameFileLineColumnKeyAndWhatIsAllowed) {
  EXPECT_EQ(actuator_file_error("[all]\nmodel = \"parametric\"\nomega_n_hz = 35.0\nxi = -1\nks_nm_per_rad = 100\nrho_per_s = 5\n"),
            "act.toml:4:6: key 'all.xi': -1 is out of range; expected a finite number > 0 and <= 10");
  EXPECT_EQ(actuator_file_error("[knee]\nmodel = \"motor\"\n[ankle]\nmodel = \"ideal\"\n"),
            "act.toml:2:9: key 'knee.model': unknown model \"motor\"; expected \"ideal\", \"parametric\" or \"physical\"");
  const std::string missing = actuator_file_error("[knee]\nmodel = \"ideal\"\n");
  EXPECT_NE(missing.find("key 'ankle': missing"), std::string::npos) << missing;
  const std::string unknown = actuator_file_error("[all]\nmodel = \"ideal\"\nxi = 1\n");
  EXPECT_NE(unknown.find("act.toml:3:6: key 'all.xi': unknown key for this model; expected one of model"),
            std::string::npos) << unknown;
  const std::string both = actuator_file_error("[all]\nmodel = \"ideal\"\n[knee]\nmodel = \"ideal\"\n");
  EXPECT_NE(both.find("key 'knee': given with [all]"), std::string::npos) << both;
  const std::string gains = actuator_file_error("[all]\nmodel = \"ideal\"\n[controller]\nkp_per_s2 = 10\n");
  EXPECT_NE(gains.find("act.toml:4:1: key 'controller.kp_per_s2': unknown key in an actuator file"), std::string::npos)
      << gains;
  // A key neither file takes is one line too, not a second one from the study config's reader offering its gains.
  const std::string typo = actuator_file_error("[all]\nmodel = \"ideal\"\n[controller]\nkp = 10\n");
  EXPECT_EQ(typo.rfind("act.toml:4:1: key 'controller.kp': unknown key in an actuator file; expected one of rate_hz", 0), 0u)
      << typo;
  EXPECT_EQ(typo.find('\n'), std::string::npos) << typo;
  EXPECT_EQ(typo.find("kp_per_s2"), std::string::npos) << typo;
  const std::string table = actuator_file_error("[all]\nmodel = \"ideal\"\n[motor]\nx = 1\n");
  EXPECT_NE(table.find("key 'motor': unknown table"), std::string::npos) << table;
  const std::string wn = actuator_file_error("[all]\nmodel = \"parametric\"\nxi = 1\nks_nm_per_rad = 1\nrho_per_s = 1\n");
  EXPECT_NE(wn.find("'all.omega_n_hz': missing; expected exactly one of omega_n_hz and bandwidth_hz"), std::string::npos)
      << wn;
  const std::string limited = actuator_file_error(
      "[all]\nmodel = \"physical\"\nrotor_inertia_kg_m2 = 1e-5\ngear_ratio = 100\nrotor_damping_nms_per_rad = 0\n"
      "ks_nm_per_rad = 100\nkp = 48\nkd = 0.28\nka = 1\npeak_torque_nm = 10\n");
  EXPECT_NE(limited.find("key 'all.derivative_filter_hz'"), std::string::npos) << limited;
  // Not written: the message says that absent is the unfiltered derivative, not only "inf".
  EXPECT_NE(limited.find("'all.derivative_filter_hz': inf (absent: no filter) is not allowed"), std::string::npos)
      << limited;
  const std::string line = actuator_file_error("[all]\nmodel = \"parametric\"\nomega_n_hz = 35.0\nxi = 0.65\nks_nm_per_rad = 100\n"
                                    "rho_per_s = 5\nno_load_speed_rad_s = 10\n");
  EXPECT_NE(line.find("act.toml:7:23: key 'all.no_load_speed_rad_s'"), std::string::npos) << line;
  EXPECT_NE(actuator_file_error("[all\n").find("act.toml:1:"), std::string::npos);
  // Every problem at once, one per line.
  const std::string several = actuator_file_error("[all]\nmodel = \"parametric\"\nomega_n_hz = -3\nxi = 0\nks_nm_per_rad = 1\nrho_per_s = 1\n");
  EXPECT_NE(several.find('\n'), std::string::npos) << several;
}

// Each within its range, gear_ratio 1e-300 and rotor_inertia_kg_m2 1e-300 give Jm = N² Jr = 0: refused at the
// file's key with its place (it was "act.toml:1:1: key 'all.jm_kg_m2'", a key the file cannot have). /dev/zero,
// a FIFO and a directory are refused before they are read (reading /dev/zero never ended).
TEST(ActuatorFile, AnUnderflowingRotorInertiaAndADeviceAreRefusedAtTheFilesKey) {
  const std::string jm = actuator_file_error("[all]\nmodel = \"physical\"\nrotor_inertia_kg_m2 = 1e-300\ngear_ratio = 1e-300\n"
                                  "rotor_damping_nms_per_rad = 0\nks_nm_per_rad = 100\nkp = 48\nkd = 0.28\nka = 1\n");
  EXPECT_EQ(jm.rfind("act.toml:3:23: key 'all.rotor_inertia_kg_m2': 1e-300 with gear_ratio = 1e-300 gives Jm = N² Jr = 0", 0),
            0u) << jm;
  EXPECT_EQ(jm.find("jm_kg_m2"), std::string::npos) << jm;
  for (const char* path : {"/dev/zero", "/tmp"}) {
    SCOPED_TRACE(path);
    try {
      load_actuator_file(path);
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(std::string("ACTUATOR: ") + path + " is not allowed", 0), 0u) << e.what();
    }
  }
}

TEST(ActuatorFile, TheExamplesLoad) {
  const std::filesystem::path dir = std::filesystem::path(SEAREQ_TEST_DATA_DIR) / ".." / ".." / "examples" / "actuators";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    SCOPED_TRACE(entry.path().string());
    const sim::ActuatorSet set = load_actuator_file(entry.path());
    EXPECT_NO_THROW(set.validate());
    ++count;
  }
  EXPECT_GE(count, 4);
}

}  // namespace
}  // namespace seareq::io
