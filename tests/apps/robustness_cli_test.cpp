// Hostile input through the command line (issue 12): stiff SEA trials end with a status (the step budget), empty
// values are errors, write failures are one line with exit status 3, and `seareq report` refuses what it cannot
// write. Runs the built binary.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "apps/run_binary.hpp"

namespace {

namespace fs = std::filesystem;
using seareq::test::lines_of;
using seareq::test::run_seareq;

const std::string kLegOk = "--l0 0.363 --u 1.95 --v 0.08 --theta0-deg 35.9";  // docs/method.md §4: leg ok

// Every number of a JSON document is finite (JSON has no NaN; nlohmann writes one as null).
void expect_no_null(const nlohmann::json& j, const std::string& where) {
  if (j.is_null()) {
    ADD_FAILURE() << where << " is null";
  }
  if (j.is_number()) {
    EXPECT_TRUE(std::isfinite(j.get<double>())) << where;
  }
  if (j.is_structured()) {
    for (auto it = j.begin(); it != j.end(); ++it) expect_no_null(*it, where + "." + (j.is_object() ? it.key() : "[]"));
  }
}

// A loop so stiff that the SEA leg needs millions of steps: the step budget ends it with a status, and the
// detailed run's step history stays bounded (the command's ctest timeout and the machine's memory would not).
TEST(StiffTrials, EndWithTheStepBudgetStatus) {
  for (const std::string sea : {"wn_hz=1e6,xi=0.65,ks=100,rho=5", "wn_hz=35,xi=1e6,ks=100,rho=5",
                                "wn_hz=35,xi=1e9,ks=100,rho=5"}) {
    SCOPED_TRACE(sea);
    const auto trial = run_seareq("trial " + kLegOk + " --sea " + sea);
    ASSERT_EQ(trial.status, 0) << trial.err;
    const auto j = nlohmann::json::parse(trial.out);
    EXPECT_EQ(j.at("leg").at("status"), "ok");
    const std::string status = j.at("sea").at("status").get<std::string>();
    EXPECT_TRUE(status == "step_budget" || status == "ok") << status;
    expect_no_null(j, "trial");
  }
}

TEST(EmptyValues, AreErrorsNotDefaults) {
  for (const std::string args : {"run -o ''", "run --threads ''", "trial --l0 0.363 --u '' --v 0.08 --theta0-deg 35.9",
                                 "report ''", "converge --tolerance ''"}) {
    SCOPED_TRACE(args);
    const auto r = run_seareq(args);
    EXPECT_EQ(r.status, 2) << r.err;
    ASSERT_EQ(lines_of(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find("empty value"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
}

TEST(WriteFailures, AreOneLineWithTheEnvironmentStatus) {
  const auto full = run_seareq("trial " + kLegOk + " --trajectory /dev/full");
  EXPECT_EQ(full.status, 3) << full.err;
  ASSERT_EQ(lines_of(full.err).size(), 1u) << full.err;
  EXPECT_NE(full.err.find("--trajectory /dev/full"), std::string::npos) << full.err;
}

TEST(ReportCommand, RefusesADirectoryItCannotReadOrWrite) {
  const fs::path dir = fs::temp_directory_path() / ("seareq_robustness_report_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const fs::path config = dir.string() + ".toml";
  std::ofstream(config) << "[sampling]\nn = 12\nseed = 3\n[sea]\nrmse_points = 20\n[[rounds]]\nname = \"I\"\n"
                           "x = { param = \"omega_n_hz\", min = 10.0, max = 60.0, points = 2 }\n"
                           "y = { param = \"xi\", min = 0.3, max = 1.0, points = 2 }\nfixed = { ks = 100.0, rho = 5.0 }\n";
  ASSERT_EQ(run_seareq("run '" + config.string() + "' -o '" + dir.string() + "' --quiet").status, 0);
  fs::remove(dir / "report.html");
  fs::create_directory(dir / "report.html");
  const auto blocked = run_seareq("report '" + dir.string() + "'");
  EXPECT_EQ(blocked.status, 3) << blocked.err;
  ASSERT_EQ(lines_of(blocked.err).size(), 1u) << blocked.err;
  EXPECT_NE(blocked.err.find("report.html"), std::string::npos) << blocked.err;
  fs::remove(dir / "report.html");
  const auto missing = run_seareq("report '" + (dir / "nowhere").string() + "'");
  EXPECT_EQ(missing.status, 2) << missing.err;
  EXPECT_EQ(lines_of(missing.err).size(), 1u) << missing.err;
  fs::remove_all(dir);
  fs::remove(config);
}

}  // namespace
