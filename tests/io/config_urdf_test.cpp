// The URDF keys of the config (issue 14): [robot] urdf, urdf_joints, urdf_tip, and [[robot.links]]
// com_lateral_m. The shipped examples/paper-leg.toml must give the paper study's results (the TOML leg) to
// 1e-12 relative; the written config must reproduce the imported chain without the URDF; errors name the key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "seareq/core/error.hpp"
#include "seareq/io/config.hpp"
#include "seareq/io/config_schema.hpp"
#include "seareq/study/pipeline.hpp"

namespace seareq::io {
namespace {

const std::filesystem::path kExamples = std::filesystem::path(SEAREQ_TEST_DATA_DIR) / ".." / ".." / "examples";

std::string urdf_config_error(const std::string& text, const std::filesystem::path& base = kExamples) {
  try {
    load_config_text(text, "t.toml", base);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kUrdfRobot =
    "[robot]\nurdf = \"paper-leg.urdf\"\nurdf_joints = [\"hip\", \"knee\", \"ankle\"]\nurdf_tip = \"foot_tip\"\n";

void expect_same_chain(const leg::LegChain& chain_a, const leg::LegChain& chain_b) {
  ASSERT_NE(chain_a.three(), nullptr);
  ASSERT_NE(chain_b.three(), nullptr);
  const leg::ChainModel<3>& a = *chain_a.three();
  const leg::ChainModel<3>& b = *chain_b.three();
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(a.links[k].length_m, b.links[k].length_m) << k;
    EXPECT_EQ(a.links[k].mass_kg, b.links[k].mass_kg) << k;
    EXPECT_EQ(a.links[k].com_offset_m, b.links[k].com_offset_m) << k;
    EXPECT_EQ(a.links[k].com_lateral_m, b.links[k].com_lateral_m) << k;
    EXPECT_EQ(a.links[k].inertia_com_kg_m2, b.links[k].inertia_com_kg_m2) << k;
  }
  EXPECT_EQ(a.coupling, b.coupling);
  EXPECT_EQ(a.coupling_sin, b.coupling_sin);
  EXPECT_EQ(a.gravity_coefficient, b.gravity_coefficient);
  EXPECT_EQ(a.gravity_coefficient_sin, b.gravity_coefficient_sin);
  EXPECT_EQ(a.body_mass_kg, b.body_mass_kg);
}

bool close(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)); }

TEST(ConfigUrdf, ShippedPaperLegConfigImportsThePaperLeg) {
  // Loaded through load_config_file from another working directory: the URDF path is the config file's.
  const study::StudyConfig c = load_config_file(kExamples / "paper-leg.toml");
  expect_same_chain(c.leg.chain, study::paper_study().leg.chain);
  EXPECT_EQ(c.urdf.path, "paper-leg.urdf");
  EXPECT_EQ(std::filesystem::path(c.urdf.resolved_path).filename(), "paper-leg.urdf");
  EXPECT_EQ(c.urdf.joints, (std::vector<std::string>{"hip", "knee", "ankle"}));
  EXPECT_EQ(c.urdf.fnv1a64.size(), 16u);
}

TEST(ConfigUrdf, ShippedPaperLegConfigReproducesTheTomlStudyPerSample) {
  // The paper study at a reduced size (every round, frontiers; no bootstrap), once with the URDF leg and once
  // with the TOML leg: every per-sample and per-grid-point number agrees to 1e-12 relative.
  const auto smaller = [](study::StudyConfig c) {
    c.sampling.n = 16;
    c.frontier.bootstrap_resamples = 0;
    return c;
  };
  const study::StudyResult urdf = study::run_study(smaller(load_config_file(kExamples / "paper-leg.toml")));
  const study::StudyResult toml = study::run_study(smaller(study::paper_study()));
  ASSERT_EQ(urdf.outcomes.size(), toml.outcomes.size());
  int ok = 0;
  for (std::size_t i = 0; i < urdf.outcomes.size(); ++i) {
    const sim::IdealLegTrial& a = urdf.outcomes[i].leg;
    const sim::IdealLegTrial& b = toml.outcomes[i].leg;
    ASSERT_EQ(a.status, b.status) << i;
    if (a.status != sim::LegStatus::ok) continue;
    ++ok;
    EXPECT_TRUE(close(a.stance_time_s, b.stance_time_s)) << i;
    for (int j = 0; j < 3; ++j) {
      EXPECT_TRUE(close(a.envelope.peak_torque_nm[j], b.envelope.peak_torque_nm[j])) << i << " " << j;
      EXPECT_TRUE(close(a.envelope.peak_power_w[j], b.envelope.peak_power_w[j])) << i << " " << j;
    }
  }
  EXPECT_GT(ok, 0);  // the comparison covered ideal-leg trials
  ASSERT_EQ(urdf.rounds.size(), toml.rounds.size());
  for (std::size_t r = 0; r < urdf.rounds.size(); ++r) {
    ASSERT_EQ(urdf.rounds[r].grid.size(), toml.rounds[r].grid.size());
    for (std::size_t g = 0; g < urdf.rounds[r].grid.size(); ++g) {
      const auto& a = urdf.rounds[r].grid[g].per_sample_rmse_m;
      const auto& b = toml.rounds[r].grid[g].per_sample_rmse_m;
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t s = 0; s < a.size(); ++s) EXPECT_TRUE(close(a[s], b[s])) << r << " " << g << " " << s;
    }
    EXPECT_EQ(urdf.rounds[r].point.line, toml.rounds[r].point.line) << r;
    for (int p = 0; p < 4; ++p) EXPECT_TRUE(close(urdf.rounds[r].point.values[p], toml.rounds[r].point.values[p])) << r;
  }
}

TEST(ConfigUrdf, WrittenConfigSpellsTheImportedLinksOut) {
  const study::StudyConfig c = load_config_text(kUrdfRobot + "body_mass_kg = 2.0\n", "t.toml", kExamples);
  const std::string text = to_toml(c);
  EXPECT_EQ(text.find("\nurdf"), std::string::npos) << text;  // needs no URDF to load again
  EXPECT_NE(text.find("# Imported from the URDF \"" + c.urdf.resolved_path + "\" (FNV-1a " + c.urdf.fnv1a64),
            std::string::npos)
      << text;
  const study::StudyConfig again = load_config_text(text, "written.toml", "/nonexistent");
  expect_same_chain(again.leg.chain, c.leg.chain);
  EXPECT_EQ(again.leg.chain.body_mass_kg, 2.0);
}

TEST(ConfigUrdf, OffLineComAndInertiaInTheTomlLinksRoundTrip) {
  const std::string text = R"([[robot.links]]
length_m = 0.2
mass_kg = 0.4
com_offset_m = -0.05
com_lateral_m = 0.03
inertia_kg_m2 = 0.001
[[robot.links]]
length_m = 0.25
mass_kg = 0.5
[[robot.links]]
length_m = 0.25
mass_kg = 0.5
com_lateral_m = -0.25
)";
  const study::StudyConfig c = load_config_text(text, "t.toml");
  EXPECT_EQ(c.leg.chain.links[0].com_lateral_m, 0.03);
  EXPECT_EQ(c.leg.chain.links[0].com_offset_m, -0.05);
  EXPECT_EQ(c.leg.chain.links[2].com_lateral_m, -0.25);
  EXPECT_EQ(c.leg.chain.links[1].com_lateral_m, 0.0);
  // The sine coupling B_13 = m_3 (a_31 b_33 − b_31 a_33) + … is what an off-line COM adds (leg/chain.hpp).
  EXPECT_NE(c.leg.chain.three()->coupling_sin(0, 2), 0.0);
  const study::StudyConfig again = load_config_text(to_toml(c), "again.toml");
  expect_same_chain(again.leg.chain, c.leg.chain);
  EXPECT_EQ(to_toml(again), to_toml(c));
}

TEST(ConfigUrdf, ComBoundsAreTheChainsPlausibilityBox) {
  const auto link = [](const std::string& field) {
    return "[[robot.links]]\nlength_m = 0.2\nmass_kg = 0.4\n" + field +
           "\n[[robot.links]]\nlength_m = 0.25\nmass_kg = 0.5\n[[robot.links]]\nlength_m = 0.25\nmass_kg = 0.5\n";
  };
  EXPECT_EQ(urdf_config_error(link("com_offset_m = 0.4")), "");  // 2 L
  EXPECT_EQ(urdf_config_error(link("com_offset_m = -0.2")), "");  // −L
  EXPECT_EQ(urdf_config_error(link("com_offset_m = 0.41")),
            "t.toml:4:16: key 'robot.links[0].com_offset_m': 0.41 is out of range; expected a number in "
            "[-length_m, 2 length_m] with length_m = 0.2");
  EXPECT_EQ(urdf_config_error(link("com_lateral_m = -0.21")),
            "t.toml:4:17: key 'robot.links[0].com_lateral_m': -0.21 is out of range; expected a number in "
            "[-length_m, length_m] with length_m = 0.2");
  EXPECT_NE(urdf_config_error(link("com_lateral_m = \"left\"")).find("key 'robot.links[0].com_lateral_m': a string is not a number"),
            std::string::npos);
}

TEST(ConfigUrdf, ErrorsNameTheKeyAndTheUrdfElement) {
  EXPECT_EQ(urdf_config_error("[robot]\nurdf_tip = \"foot_tip\"\n"),
            "t.toml:2:12: key 'robot.urdf_tip': given without robot.urdf; expected robot.urdf = \"<file>\" as well, "
            "or neither");
  EXPECT_EQ(urdf_config_error("[robot]\nurdf = \"paper-leg.urdf\"\nurdf_tip = \"foot_tip\"\n"),
            "t.toml:1:1: key 'robot.urdf_joints': missing (robot.urdf is given); expected 2 or 3 joint names from the "
            "body down, e.g. [\"hip\", \"knee\", \"ankle\"]");
  EXPECT_EQ(urdf_config_error(kUrdfRobot + "mass_model = \"uniform_rod\"\n"),
            "t.toml:5:14: key 'robot.mass_model': given with robot.urdf; expected either robot.urdf or "
            "[[robot.links]] and mass_model (the URDF gives every link's mass, COM and inertia)");
  EXPECT_NE(urdf_config_error(kUrdfRobot + "[[robot.links]]\nlength_m = 0.2\n").find("key 'robot.links': given with robot.urdf"),
            std::string::npos);
  EXPECT_EQ(urdf_config_error("[robot]\nurdf = \"paper-leg.urdf\"\nurdf_joints = [\"hip\", \"knee\", \"ankle\", \"toe\"]\n"
                     "urdf_tip = \"foot_tip\"\n"),
            "t.toml:3:15: key 'robot.urdf_joints': 4 names; expected 2 or 3 joint names from the body down, e.g. "
            "[\"hip\", \"knee\", \"ankle\"]");
  EXPECT_EQ(urdf_config_error("[robot]\nurdf = \"paper-leg.urdf\"\nurdf_joints = [\"hip\", 1, \"ankle\"]\nurdf_tip = \"foot_tip\"\n"),
            "t.toml:3:15: key 'robot.urdf_joints': an array is not an array of strings; expected 2 or 3 joint "
            "names from the body down, e.g. [\"hip\", \"knee\", \"ankle\"]");
  const std::string missing = urdf_config_error(kUrdfRobot, "/nonexistent");
  EXPECT_EQ(missing, "t.toml:2:8: key 'robot.urdf': cannot read \"/nonexistent/paper-leg.urdf\"; expected a readable "
                     "URDF file of at most 16 MiB, its path relative to the config file");
  const std::string unknown_joint =
      urdf_config_error("[robot]\nurdf = \"paper-leg.urdf\"\nurdf_joints = [\"hip\", \"knie\", \"ankle\"]\nurdf_tip = \"foot_tip\"\n");
  EXPECT_NE(unknown_joint.find("t.toml:2:8: key 'robot.urdf': "), std::string::npos) << unknown_joint;
  EXPECT_NE(unknown_joint.find("paper-leg.urdf: <joint name=\"knie\">: not found; expected a joint of the URDF"),
            std::string::npos)
      << unknown_joint;
}

// Two-segment legs (issue 14): two urdf_joints import a shank and a thigh, the same chain as two
// [[robot.links]] tables with the imported numbers; a posture rule is then an error.
TEST(ConfigUrdf, TwoJointsImportATwoSegmentLeg) {
  const std::string robot = "[robot]\nurdf = \"legs/mini-cheetah.urdf\"\nurdf_joints = [\"hip\", \"knee\"]\n"
                            "urdf_tip = \"foot\"\nbody_mass_kg = 3.3\n";
  const study::StudyConfig c = load_config_text(robot, "t.toml", kExamples);
  ASSERT_NE(c.leg.chain.two(), nullptr);
  EXPECT_EQ(c.leg.chain.link_count(), 2);
  EXPECT_NEAR(c.leg.chain.links[0].length_m, 0.175, 1e-15);  // MiniCheetah.h _kneeLinkLength
  EXPECT_NEAR(c.leg.chain.links[1].length_m, 0.209, 1e-15);  // _hipLinkLength
  // The written config spells the two links out and reads back to the same chain without the URDF.
  const study::StudyConfig again = load_config_text(to_toml(c), "written.toml", "/nonexistent");
  ASSERT_NE(again.leg.chain.two(), nullptr);
  EXPECT_EQ(again.leg.chain.two()->coupling, c.leg.chain.two()->coupling);
  EXPECT_EQ(again.leg.chain.two()->gravity_coefficient, c.leg.chain.two()->gravity_coefficient);
  EXPECT_EQ(urdf_config_error(robot + "posture = \"pantograph\"\n"),
            "t.toml:6:11: key 'robot.posture': given for a two-segment leg; expected no posture rule with two "
            "links (a two-segment leg has no redundancy; robot.knee picks its knee branch)");
}

TEST(ConfigUrdf, TwoTomlLinksAreATwoSegmentLeg) {
  const study::StudyConfig c = load_config_text(
      "[robot]\nknee = \"backward\"\n[[robot.links]]\nlength_m = 0.2\nmass_kg = 0.1\n[[robot.links]]\n"
      "length_m = 0.22\nmass_kg = 0.6\n", "t.toml");
  ASSERT_NE(c.leg.chain.two(), nullptr);
  EXPECT_EQ(c.leg.chain.two()->links[1].length_m, 0.22);
  EXPECT_EQ(c.leg.chain.total_mass_kg(), 3.0 + 0.1 + 0.6);
  EXPECT_NE(urdf_config_error("[[robot.links]]\nlength_m = 0.2\n").find("key 'robot.links': 1 entries"), std::string::npos);
}

TEST(ConfigUrdf, KeyPathSetRefusesTheUrdfKeys) {
  study::StudyConfig c = study::paper_study();
  try {
    set(c, "robot.urdf", std::string("leg.urdf"));
    FAIL() << "set accepted robot.urdf";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "key 'robot.urdf': cannot be set by key path; expected a config file's [robot] "
                                     "urdf (the loader imports it into [[robot.links]])");
  }
  EXPECT_TRUE(c.urdf.path.empty());
}

}  // namespace
}  // namespace seareq::io
