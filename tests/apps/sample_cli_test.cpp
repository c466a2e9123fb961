// `seareq sample` end to end: runs the built binary (SEAREQ_BINARY) and checks its output and exit status,
// including the issue-2 done-check (the published IHS levels and seed out).
#include <gtest/gtest.h>

#include <array>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/run_binary.hpp"

namespace {

using seareq::test::lines_of;

struct SampleRun {
  int status = -1;     // exit status of the binary
  std::string output;  // the stream that was captured
};

// Runs `seareq sample <args>`, keeping stdout (or, with capture_stderr, only stderr).
SampleRun run_sample(const std::string& args, bool capture_stderr = false) {
  const seareq::test::RunResult run = seareq::test::run_seareq("sample " + args);
  return {run.status, capture_stderr ? run.err : run.out};
}

TEST(SampleCli, PrintsThePublishedIhsDesignAsJson) {
  const SampleRun run = run_sample("--method ihs --n 10 --dims 2 --seed 17 --format json");
  ASSERT_EQ(run.status, 0) << run.output;
  const auto json = nlohmann::json::parse(run.output);
  const std::vector<std::vector<int>> expected{{10, 8}, {8, 2}, {7, 5}, {9, 9}, {6, 10},
                                               {5, 7},  {2, 6}, {4, 4}, {3, 1}, {1, 3}};
  EXPECT_EQ(json.at("levels").get<std::vector<std::vector<int>>>(), expected);
  EXPECT_EQ(json.at("seed_out").get<long long>(), 1207526547);
  EXPECT_NEAR(json.at("metrics").at("mean_min_dist").get<double>(), 2.612355, 1e-6);
  EXPECT_NEAR(json.at("metrics").at("std_min_dist").get<double>(), 0.646017, 1e-6);
  EXPECT_TRUE(json.at("metrics").contains("cov_min_dist"));
  // Unit cube, cell centres: level 10 of 10 → 0.95.
  EXPECT_EQ(json.at("values").at(0).at(0).get<double>(), 0.95);
  EXPECT_EQ(json.at("values").size(), 10u);
}

TEST(SampleCli, FourDimensionsSampleThePapersBoxAsCsvWithAHeader) {
  const SampleRun run = run_sample("--method lhs --n 7 --dims 4 --seed 3");
  ASSERT_EQ(run.status, 0) << run.output;
  const auto lines = lines_of(run.output);
  ASSERT_EQ(lines.size(), 8u);
  EXPECT_EQ(lines[0], "sample,l0,u,v,theta0_deg,level_l0,level_u,level_v,level_theta0_deg");
  const std::array<double, 4> lo{0.35, 1.5, -1.75, 35.0}, hi{0.40, 3.0, 0.5, 45.0};
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::istringstream row(lines[i]);
    std::string field;
    std::getline(row, field, ',');
    EXPECT_EQ(field, std::to_string(i));
    for (std::size_t d = 0; d < 4; ++d) {
      std::getline(row, field, ',');
      const double value = std::stod(field);
      EXPECT_GT(value, lo[d]) << lines[i];
      EXPECT_LT(value, hi[d]) << lines[i];
    }
  }
}

TEST(SampleCli, RandomJsonHasNoLevelsAndValuesRoundTrip) {
  const SampleRun run = run_sample("--method random --n 5 --dims 3 --seed 11 --format json");
  ASSERT_EQ(run.status, 0) << run.output;
  const auto json = nlohmann::json::parse(run.output);
  EXPECT_FALSE(json.contains("levels"));
  // The first coordinate is the first draw: 11 · 16807 = 184877, scaled by 4.656612875e−10, printed exactly.
  EXPECT_EQ(json.at("values").at(0).at(0).get<double>(), 184877 * 4.656612875e-10);
  EXPECT_EQ(json.at("values").size(), 5u);
}

TEST(SampleCli, CsvAndJsonCarryTheSameValues) {
  const SampleRun csv = run_sample("--method ihs --n 6 --dims 3 --seed 5 --jitter --format csv");
  const SampleRun json = run_sample("--method ihs --n 6 --dims 3 --seed 5 --jitter --format json");
  ASSERT_EQ(csv.status, 0);
  ASSERT_EQ(json.status, 0);
  const auto parsed = nlohmann::json::parse(json.output);
  const auto lines = lines_of(csv.output);
  ASSERT_EQ(lines.size(), 7u);
  EXPECT_EQ(lines[0], "sample,x1,x2,x3,level_x1,level_x2,level_x3");
  std::istringstream row(lines[1]);
  std::string field;
  std::getline(row, field, ',');
  for (int d = 0; d < 3; ++d) {
    std::getline(row, field, ',');
    EXPECT_EQ(std::stod(field), parsed.at("values").at(0).at(d).get<double>());
  }
}

TEST(SampleCli, SobolPrintsValuesInTheBoxWithMetricsAndNoLevels) {
  const SampleRun run = run_sample("--method sobol --n 64 --dims 4 --seed 9 --format json");
  ASSERT_EQ(run.status, 0) << run.output;
  const auto json = nlohmann::json::parse(run.output);
  EXPECT_EQ(json.at("method"), "sobol");
  EXPECT_FALSE(json.contains("levels"));
  EXPECT_FALSE(json.contains("duplication"));
  EXPECT_EQ(json.at("jitter"), false);
  ASSERT_EQ(json.at("values").size(), 64u);
  const std::array<double, 4> lo{0.35, 1.5, -1.75, 35.0}, hi{0.40, 3.0, 0.5, 45.0};
  for (const auto& row : json.at("values")) {
    for (std::size_t d = 0; d < 4; ++d) {
      EXPECT_GT(row.at(d).get<double>(), lo[d]);
      EXPECT_LT(row.at(d).get<double>(), hi[d]);
    }
  }
  EXPECT_GT(json.at("metrics").at("mean_min_dist").get<double>(), 0.0);
}

TEST(SampleCli, JsonIsWhatNlohmannWouldWriteForTheSameObject) {
  // The JSON is streamed row by row; it must be byte for byte the compact dump of the object it describes.
  for (const char* args : {"--method ihs --n 12 --dims 3 --seed 4 --jitter --format json",
                           "--method random --n 5 --dims 2 --seed 8 --format json",
                           "--method sobol --n 9 --dims 4 --seed 2 --format json"}) {
    const SampleRun run = run_sample(args);
    ASSERT_EQ(run.status, 0) << args;
    const auto parsed = nlohmann::ordered_json::parse(run.output);
    EXPECT_EQ(parsed.dump() + "\n", run.output) << args;
  }
}

TEST(SampleCli, HelpNamesTheUnits) {
  const SampleRun run = run_sample("--help");
  EXPECT_EQ(run.status, 0);
  for (const char* text : {"--method", "--duplication", "--jitter", "theta0_deg", "m/s", "deg"}) {
    EXPECT_NE(run.output.find(text), std::string::npos) << text;
  }
}

TEST(SampleCli, BadArgumentsPrintOneLineAndExitTwo) {
  struct Case {
    std::string args;
    std::string mentions;  // the argument (and value) the message must name
  };
  const std::vector<Case> cases{
      {"--method halton --n 10 --dims 2 --seed 1", "halton"},
      {"--method ihs --n 0 --dims 2 --seed 1", "--n"},
      {"--method ihs --n ten --dims 2 --seed 1", "ten"},
      {"--method ihs --n 10 --dims 0 --seed 1", "--dims"},
      {"--method ihs --n 10 --dims 2 --seed 0", "--seed"},
      {"--method ihs --n 10 --dims 2 --seed 2147483647", "2147483647"},
      {"--method ihs --n 10 --dims 2 --seed 1 --duplication 0", "--duplication"},
      {"--method ihs --n 10 --dims 2 --seed 1 --format xml", "xml"},
      {"--method ihs --n 10 --dims 2", "--seed"},
      {"--method ihs --n 10 --dims 2 --seed", "--seed"},
      // Absurd sizes are refused with their bound before any work (they used to end in bad_alloc after many GB).
      {"--method ihs --n 10 --dims 1000000 --seed 1", "--dims: 1000000 is not allowed; expected an integer in [1, 64]"},
      {"--method lhs --n 10 --dims 2 --seed 1 --duplication 100000000",
       "--duplication: 100000000 is not allowed; expected an integer in [1, 1000]"},
      {"--method sobol --n 2000000 --dims 2 --seed 1", "--n: 2000000 is not allowed; expected an integer in [1, 1000000]"},
      {"--method sobol --n 200000 --dims 64 --seed 1", "[1, 156250] for --dims 64"},
      {"--method ihs --n 30000 --dims 4 --seed 1", "22360"},
      {"--method ihs --n 10000 --dims 16 --seed 1 --duplication 1000", "--duplication: 1000 is not allowed; expected an integer in [1, 1] for n = 10000 in 16 dimensions"},
      // Empty values are errors, never a default.
      {"--method ihs --n '' --dims 2 --seed 1", "--n: an empty value is not allowed"},
      {"--method ihs --n 10 --dims '' --seed 1", "--dims: an empty value is not allowed"},
      {"--method ihs --n 10 --dims 2 --seed ''", "--seed: an empty value is not allowed"},
      {"--method ihs --n 10 --dims 2 --seed 1 --duplication ''", "--duplication: an empty value is not allowed"},
      {"--method '' --n 10 --dims 2 --seed 1", "--method: an empty value is not allowed"},
      {"--method ihs --n 10 --dims 2 --seed 1 --format ''", "--format: an empty value is not allowed"},
  };
  for (const Case& c : cases) {
    const SampleRun run = run_sample(c.args, /*capture_stderr=*/true);
    EXPECT_EQ(run.status, 2) << c.args;
    const auto lines = lines_of(run.output);
    ASSERT_EQ(lines.size(), 1u) << c.args << "\n" << run.output;
    EXPECT_NE(lines[0].find(c.mentions), std::string::npos) << c.args << ": " << lines[0];
  }
  // A rejected value leaves stdout empty.
  EXPECT_EQ(run_sample("--method ihs --n 0 --dims 2 --seed 1").output, "");
}

}  // namespace
