// Config loading (issue 6 items 1–2): defaults, round trip through to_toml, and one test per kind of
// validation message, each with its FILE:LINE:COL.
#include <gtest/gtest.h>

#include <fstream>

#include "seareq/core/error.hpp"
#include "seareq/core/units.hpp"
#include "seareq/io/config.hpp"

namespace seareq::io {
namespace {

using study::SeaParam;

std::string error_of(const std::string& text) {
  try {
    load_config_text(text, "t.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, EmptyFileIsThePaperStudy) {
  const study::StudyConfig c = load_config_text("", "empty.toml");
  EXPECT_EQ(to_toml(c), to_toml(study::paper_study()));
  const auto paper = leg::paper_leg();
  EXPECT_EQ(c.leg.chain.three()->coupling, paper.coupling);
  EXPECT_EQ(c.leg.chain.three()->gravity_coefficient, paper.gravity_coefficient);
  EXPECT_EQ(c.sampling.n, 300);
  EXPECT_EQ(c.sampling.seed, 1);
  ASSERT_EQ(c.rounds.size(), 4u);
  EXPECT_EQ(c.rounds[1].x.min.from_round, "I");
  EXPECT_EQ(c.output_dir, "seareq-out/paper");
}

TEST(Config, DefaultsRoundTrip) {
  const std::string text = to_toml(study::paper_study());
  const study::StudyConfig c = load_config_text(text, "defaults.toml");
  EXPECT_EQ(to_toml(c), text);
  EXPECT_EQ(c.leg.chain.three()->coupling, leg::paper_leg().coupling);
  EXPECT_EQ(std::get<leg::Pantograph>(c.leg.posture).min_fold_rad, deg_to_rad(10.0));
}

TEST(Config, EveryKeyIsReadAndRoundTrips) {
  const std::string text = R"(
[robot]
g_m_s2 = 9.8
body_mass_kg = 2.5
mass_model = "uniform_rod"
knee = "backward"
min_fold_deg = 12.5
[[robot.links]]
length_m = 0.2
mass_kg = 0.4
[[robot.links]]
length_m = 0.3
mass_kg = 0.6
com_offset_m = 0.1
inertia_kg_m2 = 0.002
[[robot.links]]
length_m = 0.25
mass_kg = 0.5
[controller]
kp_per_s2 = 300
kd_per_s = 30.5
[slip.box]
l0_m = [0.3, 0.45]
u_m_s = [1, 2]
v_m_s = [-1, 0.25]
theta0_deg = [30, 40]
[sampling]
method = "lhs"
n = 40
seed = 7
duplication = 3
jitter = true
[shooting]
k_dimless_min = 2
k_dimless_max = 1000
scan_points = 32
k_rel_tol = 1e-9
symmetry_tol = 1e-5
t_max_s = 1.5
collapse_fraction = 0.1
[shooting.integration]
abs_tol = 1e-10
rel_tol = 1e-9
initial_step_s = 1e-5
max_step_s = 0.005
[integration]
abs_tol = 1e-11
rel_tol = 1e-10
t_max_s = 1.0
[sea]
initial = "unloaded"
rmse_points = 50
[sea.integration]
rel_tol = 1e-7
max_step_s = 0.002
[[rounds]]
name = "A"
x = { param = "ks", min = 10, max = 400, points = 3 }
y = { param = "rho", min = 1, max = 9, points = 4 }
fixed = { omega_n_hz = 30, xi = 0.7 }
criterion = { kind = "rmse_max_m", value = 0.002 }
[[rounds]]
name = "B"
x = { param = "omega_n_hz", min = 20, max = 50 }
y = { param = "xi", min = 0.4, max = 1 }
fixed = { ks = "A", rho = "A" }
criterion = { kind = "rmse_of_round", round = "A" }
[requirements]
rho = "higher"
[output]
dir = "out/x \"y\""
)";
  const study::StudyConfig c = load_config_text(text, "all.toml");
  EXPECT_EQ(c.leg.chain.gravity_m_s2, 9.8);
  EXPECT_EQ(c.leg.chain.body_mass_kg, 2.5);
  EXPECT_EQ(c.mass_model, leg::MassModel::uniform_rod);
  EXPECT_EQ(c.leg.chain.links[0].com_offset_m, 0.1);               // uniform rod default: L/2
  EXPECT_DOUBLE_EQ(c.leg.chain.links[0].inertia_com_kg_m2, 0.4 * 0.04 / 12.0);
  EXPECT_EQ(c.leg.chain.links[1].inertia_com_kg_m2, 0.002);
  EXPECT_EQ(std::get<leg::Pantograph>(c.leg.posture).knee, leg::KneeBranch::backward);
  EXPECT_EQ(c.leg.gains.kd_per_s, 30.5);
  EXPECT_EQ(c.box.ranges[0].lo, 0.3);
  EXPECT_EQ(c.box.ranges[0].name, "l0");
  EXPECT_EQ(c.box.ranges[3].hi, 40.0);
  EXPECT_EQ(c.sampling.method, sampling::SamplingMethod::lhs);
  EXPECT_EQ(c.sampling.n, 40);
  EXPECT_TRUE(c.sampling.jitter);
  EXPECT_EQ(c.shooting.scan_points, 32);
  EXPECT_EQ(c.shooting.stance.tolerances.max_step_s, 0.005);
  EXPECT_EQ(c.leg.tolerances.abs, 1e-11);
  EXPECT_EQ(c.leg.tolerances.max_step_s, ode::Tolerances{}.max_step_s);  // absent: default
  EXPECT_EQ(c.leg.t_max_s, 1.0);
  EXPECT_EQ(c.sea_initial, actuator::SeaInitial::unloaded);
  EXPECT_EQ(c.leg.rmse_points, 50);
  EXPECT_EQ(c.leg.sea_tolerances.rel, 1e-7);
  EXPECT_EQ(c.leg.sea_tolerances.max_step_s, 0.002);
  EXPECT_EQ(c.leg.sea_tolerances.abs, sim::LegSetup{}.sea_tolerances.abs);  // absent: the SEA stage's default
  ASSERT_EQ(c.rounds.size(), 2u);
  EXPECT_EQ(c.rounds[0].criterion.kind, study::Criterion::Kind::rmse);
  EXPECT_EQ(c.rounds[0].x.points, 3);
  EXPECT_EQ(c.rounds[1].x.points, 5);
  EXPECT_EQ(c.rounds[1].fixed[0].param, SeaParam::ks);
  EXPECT_EQ(c.rounds[1].fixed[0].value.from_round, "A");
  EXPECT_EQ(c.demanding[3], study::Demanding::higher);
  EXPECT_EQ(c.output_dir, "out/x \"y\"");

  const std::string written = to_toml(c);
  const study::StudyConfig back = load_config_text(written, "written.toml");
  EXPECT_EQ(to_toml(back), written);
  EXPECT_EQ(back.leg.chain.three()->coupling, c.leg.chain.three()->coupling);
  EXPECT_EQ(back.leg.chain.three()->inertia_kg_m2, c.leg.chain.three()->inertia_kg_m2);
  EXPECT_EQ(std::get<leg::Pantograph>(back.leg.posture).min_fold_rad,
            std::get<leg::Pantograph>(c.leg.posture).min_fold_rad);
}

TEST(ConfigErrors, ParseErrorHasLineAndColumn) {
  EXPECT_EQ(error_of("[robot]\nbody_mass_kg = = 3\n").rfind("t.toml:2:", 0), 0u) << error_of("[robot]\nx = = 3\n");
}

TEST(ConfigErrors, UnknownKeys) {
  const std::string e = error_of("[robot]\nbody_mas_kg = 3.0\n[nonsense]\n");
  EXPECT_NE(e.find("t.toml:2:1: key 'robot.body_mas_kg': unknown key; expected one of g_m_s2, body_mass_kg"),
            std::string::npos) << e;
  EXPECT_NE(e.find("t.toml:3:2: key 'nonsense': unknown key; expected one of robot"), std::string::npos) << e;
}

TEST(ConfigErrors, WrongTypes) {
  const std::string e = error_of("[sampling]\nn = \"many\"\njitter = 1\n[robot]\nbody_mass_kg = true\n");
  EXPECT_NE(e.find("t.toml:2:5: key 'sampling.n': a string is not an integer; expected an integer in [2, "),
            std::string::npos) << e;
  EXPECT_NE(e.find("t.toml:3:10: key 'sampling.jitter': an integer is not a boolean; expected true or false"),
            std::string::npos) << e;
  EXPECT_NE(e.find("t.toml:5:16: key 'robot.body_mass_kg': a boolean is not a number; expected a finite number > 0"),
            std::string::npos) << e;
}

TEST(ConfigErrors, CollectsEveryProblemOneLineEach) {
  const std::string e = error_of("[robot]\nbody_mass_kg = -1\ng_m_s2 = -9.81\n[sea]\nrmse_points = 1\n");
  int lines = 1;
  for (char ch : e) lines += ch == '\n';
  EXPECT_EQ(lines, 3) << e;
  EXPECT_NE(e.find("t.toml:2:16: key 'robot.body_mass_kg': -1 is out of range; expected a finite number > 0"),
            std::string::npos) << e;
}

TEST(ConfigErrors, IhsSampleCountBound) {
  const std::string e = error_of("[sampling]\nn = 30000\n");
  EXPECT_NE(e.find("t.toml:2:5: key 'sampling.n': 30000 is too large for IHS; expected at most 22360"),
            std::string::npos) << e;
  // IHS's time, duplication · n² · dims ≤ 2e9: n = 20 000 at the default duplication 5 is refused at load (it
  // was taken, and the draw refused it when the run reached it), at duplication 1 accepted.
  const std::string d = error_of("[sampling]\nn = 20000\n");
  EXPECT_NE(d.find("key 'sampling.duplication': 5 is too large for IHS with n = 20000; expected at most 1"),
            std::string::npos) << d;
  EXPECT_EQ(error_of("[sampling]\nn = 20000\nduplication = 1\n"), "");
  EXPECT_EQ(error_of("[sampling]\nmethod = \"lhs\"\nn = 30000\n"), "");  // LHS has no such bound
  EXPECT_EQ(error_of("[sampling]\nmethod = \"sobol\"\nn = 1000000\n"), "");  // nor Sobol'
}

TEST(Config, SobolIsASamplingMethodAndRoundTrips) {
  const study::StudyConfig c = load_config_text("[sampling]\nmethod = \"sobol\"\nn = 50000\n", "sobol.toml");
  EXPECT_EQ(c.sampling.method, sampling::SamplingMethod::sobol);
  EXPECT_EQ(c.sampling.n, 50000);
  const std::string text = to_toml(c);
  EXPECT_NE(text.find("method = \"sobol\""), std::string::npos) << text;
  EXPECT_EQ(to_toml(load_config_text(text, "again.toml")), text);
}

TEST(ConfigErrors, SeaIntegration) {
  const std::string e = error_of("[sea.integration]\nrel_tol = -1e-6\nrtol = 1\n");
  EXPECT_NE(e.find("t.toml:2:11: key 'sea.integration.rel_tol': -1e-06 is out of range; expected a finite number > 0"),
            std::string::npos) << e;
  EXPECT_NE(e.find("t.toml:3:1: key 'sea.integration.rtol': unknown key"), std::string::npos) << e;
}

TEST(ConfigErrors, MinAboveMax) {
  const std::string e = error_of("[slip.box]\nu_m_s = [3.0, 1.5]\n[shooting]\nk_dimless_min = 5000\n");
  EXPECT_NE(e.find("t.toml:2:9: key 'slip.box.u_m_s': min 3 is not below max 1.5; expected [min, max] with min < max"),
            std::string::npos) << e;
  EXPECT_NE(e.find("t.toml:4:17: key 'shooting.k_dimless_min': min 5000 is not below"), std::string::npos) << e;
}

TEST(ConfigErrors, NonPositiveLengthsAndMasses) {
  std::string text = "[[robot.links]]\nlength_m = 0\n[[robot.links]]\nmass_kg = -0.5\n[[robot.links]]\n";
  const std::string e = error_of(text);
  EXPECT_NE(e.find("t.toml:2:12: key 'robot.links[0].length_m': 0 is out of range; expected a finite number > 0"),
            std::string::npos) << e;
  EXPECT_NE(e.find("t.toml:4:11: key 'robot.links[1].mass_kg': -0.5 is out of range"), std::string::npos) << e;
  EXPECT_NE(error_of("[[robot.links]]\n").find("key 'robot.links': 1 entries"), std::string::npos);
  EXPECT_NE(error_of("[slip.box]\nl0_m = [0.0, 0.4]\n").find("key 'slip.box.l0_m[0]': 0 is out of range"),
            std::string::npos);
}

const char* kRoundHead = "[[rounds]]\nname = \"I\"\n";

TEST(ConfigErrors, OnePointSweep) {
  const std::string e = error_of(std::string(kRoundHead) +
                                 "x = { param = \"omega_n_hz\", min = 10, max = 10, points = 1 }\n"
                                 "y = { param = \"xi\", min = 0.3, max = 1.0 }\nfixed = { ks = 100, rho = 5 }\n");
  EXPECT_NE(e.find("t.toml:3:35: key 'rounds[0].x.min': min 10 is not below max 10"), std::string::npos) << e;
  EXPECT_NE(e.find("t.toml:3:58: key 'rounds[0].x.points': 1 is out of range; expected an integer in [2, 1000]"),
            std::string::npos) << e;
}

TEST(ConfigErrors, RoundReferences) {
  const std::string e = error_of(
      std::string(kRoundHead) +
      "x = { param = \"omega_n_hz\", min = \"II\", max = 60 }\ny = { param = \"xi\", min = \"nope\", max = 1.0 }\n"
      "fixed = { ks = 100, rho = \"I\" }\ncriterion = { kind = \"rmse_of_round\", round = \"II\" }\n"
      "[[rounds]]\nname = \"II\"\nx = { param = \"ks\", min = 10, max = 500 }\ny = { param = \"rho\", min = 1, max = 10 }\n"
      "fixed = { omega_n_hz = \"I\", xi = \"I\" }\n");
  EXPECT_NE(e.find("t.toml:3:35: key 'rounds[0].x.min': round \"II\" comes later; expected a number or the name of "
                   "an earlier round"), std::string::npos) << e;
  EXPECT_NE(e.find("t.toml:4:27: key 'rounds[0].y.min': no round is named \"nope\""), std::string::npos) << e;
  EXPECT_NE(e.find("t.toml:5:27: key 'rounds[0].fixed.rho': round \"I\" refers to itself"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'rounds[0].criterion.round': round \"II\" comes later"), std::string::npos) << e;
  EXPECT_EQ(e.find("rounds[1]"), std::string::npos) << e;  // round II refers to I: fine
}

TEST(ConfigErrors, UnknownNames) {
  const std::string e = error_of(
      "[robot]\nposture = \"crouch\"\nmass_model = \"cloud\"\nknee = \"sideways\"\n[sampling]\nmethod = \"halton\"\n"
      "[sea]\ninitial = \"hot\"\n[requirements]\nxi = \"either\"\n" + std::string(kRoundHead) +
      "x = { param = \"omega\", min = 10, max = 60 }\ny = { param = \"xi\", min = 0.3, max = 1.0 }\n"
      "fixed = { ks = 100, rho = 5 }\ncriterion = { kind = \"best\" }\n");
  EXPECT_NE(e.find("t.toml:2:11: key 'robot.posture': unknown value \"crouch\"; expected \"pantograph\""),
            std::string::npos) << e;
  EXPECT_NE(e.find("key 'robot.mass_model': unknown value \"cloud\"; expected \"distal_point\" or \"uniform_rod\""),
            std::string::npos) << e;
  EXPECT_NE(e.find("key 'robot.knee': unknown value \"sideways\""), std::string::npos) << e;
  EXPECT_NE(e.find("key 'sampling.method': unknown value \"halton\"; expected \"ihs\", \"lhs\", \"random\" or \"sobol\""),
            std::string::npos) << e;
  EXPECT_NE(e.find("key 'sea.initial': unknown value \"hot\""), std::string::npos) << e;
  EXPECT_NE(e.find("key 'requirements.xi': unknown value \"either\""), std::string::npos) << e;
  EXPECT_NE(e.find("t.toml:13:15: key 'rounds[0].x.param': unknown parameter \"omega\"; expected \"omega_n_hz\""),
            std::string::npos) << e;
  EXPECT_NE(e.find("key 'rounds[0].criterion.kind': unknown value \"best\""), std::string::npos) << e;
}

TEST(ConfigErrors, RoundStructure) {
  const std::string e = error_of("[[rounds]]\nname = \"I\"\nx = { param = \"xi\", min = 0.3, max = 1 }\n"
                                 "y = { param = \"xi\", min = 0.3, max = 1 }\nfixed = { xi = 1 }\n"
                                 "[[rounds]]\nname = \"I\"\n");
  EXPECT_NE(e.find("key 'rounds[0].y.param': parameter swept twice"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'rounds[0].fixed.xi': the parameter is also swept"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'rounds[1].name': a second round named \"I\""), std::string::npos) << e;
  EXPECT_NE(e.find("key 'rounds[1].x': missing"), std::string::npos) << e;
}

TEST(ConfigErrors, UnreadableFile) {
  EXPECT_THROW(load_config_file("/nonexistent/seareq.toml"), InputError);
}

// Issue 12: inputs that are not configs, unsafe round names, values whose work is unbounded.
TEST(ConfigFiles, ADirectoryOrADeviceIsNotAConfig) {
  for (const char* path : {"/tmp", "/dev/zero", "/dev/null"}) {
    try {
      load_config_file(path);
      ADD_FAILURE() << path;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string(path) + ":1:1: not a regular file"), std::string::npos) << e.what();
    }
  }
}

TEST(ConfigErrors, RoundNamesAreSafeFileNames) {
  const std::string head = "[[rounds]]\nname = ";
  const std::string rest = "\nx = { param = \"omega_n_hz\", min = 10, max = 60 }\ny = { param = \"xi\", min = 0.3, max = 1 }\n"
                           "fixed = { ks = 100, rho = 5 }\n";
  EXPECT_EQ(error_of(head + "\"Round_2-b\"" + rest), "");
  EXPECT_NE(error_of(head + "\"../x\"" + rest).find("t.toml:2:8: key 'rounds[0].name': \"../x\" has a character other"),
            std::string::npos) << error_of(head + "\"../x\"" + rest);
  EXPECT_NE(error_of(head + "\"" + std::string(65, 'a') + "\"" + rest).find("key 'rounds[0].name': 65 characters"),
            std::string::npos);
  EXPECT_NE(error_of(head + "\"\"" + rest).find("key 'rounds[0].name': empty"), std::string::npos);
  EXPECT_NE(error_of(head + "\"a\\u0001\"" + rest).find("key 'rounds[0].name'"), std::string::npos);
}

TEST(ConfigErrors, BoundedWork) {
  // The values of issue 12 that ran for minutes or took gigabytes are refused, with the key and its range.
  const std::pair<const char*, const char*> cases[] = {
      {"[integration]\nmax_step_s = 1e-300\n", "key 'integration.max_step_s': 1e-300 is out of range"},
      {"[sea.integration]\nrel_tol = 1e-300\n",
       "key 'sea.integration.rel_tol': 1e-300 is out of range; expected a finite number > 0 and in [1e-14, 0.01]"},
      {"[shooting]\nk_dimless_max = 1e300\n", "key 'shooting.k_dimless_max': 1e+300 is out of range"},
      {"[[robot.links]]\nmass_kg = 2147483648.0\n[[robot.links]]\n[[robot.links]]\n",
       "key 'robot.links[0].mass_kg': 2147483648 is out of range"},
      {"[sea]\nrmse_points = 1000000\n", "key 'sea.rmse_points': 1000000 is out of range"},
      {"[shooting]\nscan_points = 100000\n", "key 'shooting.scan_points': 100000 is out of range"},
      {"[[rounds]]\nname = \"I\"\nx = { param = \"omega_n_hz\", min = 10, max = 1e6 }\n"
       "y = { param = \"xi\", min = 0.3, max = 1e6 }\nfixed = { ks = 100, rho = 5 }\n",
       "key 'rounds[0].x.max': 1e+06 is out of range; expected a finite number > 0 and <= 1000"},
  };
  for (const auto& [text, message] : cases) EXPECT_NE(error_of(text).find(message), std::string::npos) << error_of(text);
}

// The step budget of each integrating stage (issue 12) is a key of its table; absent, the stage's default.
TEST(Config, StepBudgetsAreKeysOfEachIntegrationTable) {
  const study::StudyConfig c = load_config_text(
      "[shooting.integration]\nmax_steps = 10\n[integration]\nmax_steps = 100000\n", "t.toml");
  EXPECT_EQ(c.shooting.stance.tolerances.max_steps, 10);
  EXPECT_EQ(c.leg.tolerances.max_steps, 100000);
  EXPECT_EQ(c.leg.sea_tolerances.max_steps, ode::Tolerances{}.max_steps);
  EXPECT_EQ(ode::Tolerances{}.max_steps, 20000);
  const std::string written = to_toml(c);
  EXPECT_NE(written.find("max_steps = 10\n"), std::string::npos) << written;
  EXPECT_EQ(load_config_text(written, "w.toml").leg.tolerances.max_steps, 100000);
  EXPECT_NE(error_of("[sea.integration]\nmax_steps = 100001\n")
                .find("t.toml:2:13: key 'sea.integration.max_steps': 100001 is out of range"),
            std::string::npos) << error_of("[sea.integration]\nmax_steps = 100001\n");
  EXPECT_NE(error_of("[integration]\nmax_steps = 9\n").find("key 'integration.max_steps': 9 is out of range"),
            std::string::npos);
  EXPECT_NE(error_of("[integration]\nmax_steps = 2e4\n").find("key 'integration.max_steps'"), std::string::npos);
}

TEST(ConfigHash, Fnv1a64KnownValues) {
  EXPECT_EQ(fnv1a64_hex(""), "cbf29ce484222325");
  EXPECT_EQ(fnv1a64_hex("a"), "af63dc4c8601ec8c");
}

}  // namespace
}  // namespace seareq::io

namespace seareq::io {
namespace {

// Issue 11's keys: the criterion's statistic and reference, the lookup flag, [frontier]; rmse_max_m is read as
// rmse_m and written back under its new name.
TEST(Config, CriterionStatisticReferenceLookupAndFrontierKeys) {
  const std::string text = R"([[rounds]]
name = "A"
x = { param = "omega_n_hz", min = 20, max = 50, points = 3 }
y = { param = "xi", min = 0.4, max = 1, points = 3 }
fixed = { ks = 100, rho = 5 }
criterion = { kind = "reduction_min", value = 0.9, statistic = "p95", reference = { omega_n_hz = 10, xi = 0.3 } }
[[rounds]]
name = "B"
x = { param = "ks", min = 10, max = 400 }
y = { param = "rho", min = 1, max = 9 }
fixed = { omega_n_hz = "A", xi = "A" }
criterion = { kind = "rmse_max_m", value = 0.002, statistic = "max" }
lookup = true
[frontier]
rel_tol = 1e-6
max_evaluations = 12
bootstrap_resamples = 0
bootstrap_seed = 99
)";
  const study::StudyConfig c = load_config_text(text, "issue11.toml");
  ASSERT_EQ(c.rounds.size(), 2u);
  EXPECT_EQ(c.rounds[0].criterion.statistic, study::Statistic::p95);
  EXPECT_EQ(c.rounds[0].criterion.reference[0], 10.0);
  EXPECT_EQ(c.rounds[0].criterion.reference[1], 0.3);
  EXPECT_FALSE(c.rounds[0].criterion.reference[2].has_value());
  EXPECT_FALSE(c.rounds[0].lookup);
  EXPECT_EQ(c.rounds[1].criterion.kind, study::Criterion::Kind::rmse);
  EXPECT_EQ(c.rounds[1].criterion.statistic, study::Statistic::max);
  EXPECT_TRUE(c.rounds[1].lookup);
  EXPECT_EQ(c.frontier.rel_tol, 1e-6);
  EXPECT_EQ(c.frontier.max_evaluations, 12);
  EXPECT_EQ(c.frontier.bootstrap_resamples, 0);
  EXPECT_EQ(c.frontier.bootstrap_seed, 99);
  const std::string written = to_toml(c);
  EXPECT_NE(written.find("kind = \"rmse_m\""), std::string::npos) << written;
  EXPECT_EQ(written.find("rmse_max_m"), std::string::npos) << written;
  const study::StudyConfig back = load_config_text(written, "written.toml");
  EXPECT_EQ(to_toml(back), written);
  EXPECT_EQ(back.rounds[0].criterion.reference, c.rounds[0].criterion.reference);
  // The defaults: the paper study's round IV is a lookup, the others are not; B = 1000, seed derived.
  const study::StudyConfig paper = load_config_text("", "empty.toml");
  ASSERT_EQ(paper.rounds.size(), 4u);
  EXPECT_FALSE(paper.rounds[2].lookup);
  EXPECT_TRUE(paper.rounds[3].lookup);
  EXPECT_EQ(paper.frontier.bootstrap_resamples, 1000);
  EXPECT_EQ(paper.frontier.bootstrap_seed, 0);
  EXPECT_EQ(paper.frontier.rel_tol, 1e-4);
}

TEST(ConfigErrors, CriterionReferenceAndFrontierKeys) {
  const std::string head = "[[rounds]]\nname = \"A\"\nx = { param = \"omega_n_hz\", min = 20, max = 50 }\n"
                           "y = { param = \"xi\", min = 0.4, max = 1 }\nfixed = { ks = 100, rho = 5 }\n";
  EXPECT_NE(error_of(head + "criterion = { kind = \"reduction_min\", reference = { ks = 50 } }\n")
                .find("key 'rounds[0].criterion.reference.ks': the parameter is not swept by this round; expected a "
                      "swept parameter (omega_n_hz or xi)"),
            std::string::npos);
  EXPECT_NE(error_of(head + "criterion = { kind = \"rmse_m\", value = 0.001, reference = { xi = 0.5 } }\n")
                .find("key 'rounds[0].criterion.reference.xi': a reference with kind = \"rmse_m\""),
            std::string::npos);
  EXPECT_NE(error_of(head + "criterion = { kind = \"reduction_min\", statistic = \"mean\" }\n")
                .find("key 'rounds[0].criterion.statistic': unknown value \"mean\"; expected \"pooled\", \"p95\" or "
                      "\"max\""),
            std::string::npos);
  EXPECT_NE(error_of(head + "criterion = { kind = \"reduction_min\", reference = { omega_n_hz = 0 } }\n")
                .find("key 'rounds[0].criterion.reference.omega_n_hz': 0 is out of range"),
            std::string::npos);
  EXPECT_NE(error_of(head + "lookup = 1\n").find("key 'rounds[0].lookup': an integer is not a boolean"),
            std::string::npos);
  EXPECT_NE(error_of("[frontier]\nrel_tol = 0.5\n").find("key 'frontier.rel_tol': 0.5 is out of range"),
            std::string::npos);
  EXPECT_NE(error_of("[frontier]\nbootstrap_resamples = -1\n").find("key 'frontier.bootstrap_resamples': -1 is out"),
            std::string::npos);
  EXPECT_NE(error_of("[frontier]\nreltol = 1e-3\n").find("key 'frontier.reltol': unknown key"), std::string::npos);
}

}  // namespace
}  // namespace seareq::io

// The second posture rule (issue 14): posture = "coupled" with its ratio, which the pantograph refuses.
namespace seareq::io {
namespace {

TEST(Config, CoupledPostureRoundTrips) {
  const study::StudyConfig c = load_config_text(
      "[robot]\nposture = \"coupled\"\nankle_knee_ratio = -0.5\nknee = \"backward\"\nmin_fold_deg = 12.0\n", "t.toml");
  const auto& rule = std::get<leg::CoupledAnkle>(c.leg.posture);
  EXPECT_EQ(rule.ankle_knee_ratio, -0.5);
  EXPECT_EQ(rule.knee, leg::KneeBranch::backward);
  EXPECT_EQ(rule.min_fold_rad, deg_to_rad(12.0));
  const std::string text = to_toml(c);
  EXPECT_NE(text.find("posture = \"coupled\"\nankle_knee_ratio = -0.5\n"), std::string::npos) << text;
  EXPECT_EQ(to_toml(load_config_text(text, "again.toml")), text);
  // Without the ratio: λ = 1, the pantograph's shape. The pantograph writes no ratio.
  EXPECT_EQ(std::get<leg::CoupledAnkle>(load_config_text("[robot]\nposture = \"coupled\"\n", "t.toml").leg.posture)
                .ankle_knee_ratio,
            1.0);
  EXPECT_EQ(to_toml(study::paper_study()).find("ankle_knee_ratio"), std::string::npos);
}

TEST(ConfigErrors, AnkleKneeRatio) {
  EXPECT_EQ(error_of("[robot]\nankle_knee_ratio = 0.5\n"),
            "t.toml:2:20: key 'robot.ankle_knee_ratio': not used by posture = \"pantograph\"; expected posture = "
            "\"coupled\", or no ratio");
  EXPECT_EQ(error_of("[robot]\nposture = \"coupled\"\nankle_knee_ratio = 2.5\n"),
            "t.toml:3:20: key 'robot.ankle_knee_ratio': 2.5 is out of range; expected a finite number >= -2 and <= 2");
}

}  // namespace
}  // namespace seareq::io
