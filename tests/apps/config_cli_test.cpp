// Config files through the command line (issue 6 items 1–3): `seareq config`, `seareq run CONFIG`, bad
// configs (exit 2, one FILE:LINE:COL line per problem, nothing on disk) and the run record.
#include "support/files.hpp"
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "apps/run_binary.hpp"

namespace {

namespace fs = std::filesystem;
using seareq::test::lines_of;
using seareq::test::run_seareq;

// A fresh scratch directory per test, removed afterwards.
class ConfigCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("seareq_config_cli_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  static std::string read(const fs::path& path) { return seareq::test::read_file(path); }
  fs::path dir_;
};

// Twelve samples and two 2 × 2 rounds: the paper study's seconds would be too slow for a unit test.
std::string tiny_config(const fs::path& out) {
  return "[sampling]\nn = 12\nseed = 3\n[sea]\nrmse_points = 20\n"
         "[[rounds]]\nname = \"I\"\nx = { param = \"omega_n_hz\", min = 10.0, max = 60.0, points = 2 }\n"
         "y = { param = \"xi\", min = 0.3, max = 1.0, points = 2 }\nfixed = { ks = 100.0, rho = 5.0 }\n"
         "[[rounds]]\nname = \"II\"\nx = { param = \"ks\", min = 10.0, max = 500.0, points = 2 }\n"
         "y = { param = \"rho\", min = 1.0, max = 10.0, points = 2 }\nfixed = { omega_n_hz = \"I\", xi = \"I\" }\n"
         "criterion = { kind = \"rmse_of_round\", round = \"I\" }\n[output]\ndir = \"" +
         out.string() + "\"\n";
}

TEST_F(ConfigCli, DefaultsAreValidTomlThatLoadsBackUnchanged) {
  const auto defaults = run_seareq("config --defaults");
  ASSERT_EQ(defaults.status, 0) << defaults.err;
  EXPECT_NE(defaults.out.find("[[rounds]]"), std::string::npos);
  const fs::path file = write("defaults.toml", defaults.out);
  const auto back = run_seareq("config '" + file.string() + "'");
  ASSERT_EQ(back.status, 0) << back.err;
  EXPECT_EQ(back.out, defaults.out);
  const auto empty = run_seareq("config '" + write("empty.toml", "").string() + "'");
  EXPECT_EQ(empty.out, defaults.out);  // an empty file is the paper study
  // The chain it built closes the output, as comments: the paper's leg, point masses at the upper ends.
  EXPECT_NE(defaults.out.find("#   link 1 (foot): length 0.25 m, mass 0.5 kg, COM (0.25, 0) m, inertia 0 kg·m²\n"),
            std::string::npos)
      << defaults.out;
  EXPECT_NE(defaults.out.find("#   body 3 kg at the hip, g = 9.81 m/s², total mass 4.5 kg\n"), std::string::npos);
}

TEST_F(ConfigCli, PaperExampleIsTheEmbeddedStudy) {
  const auto example = run_seareq(std::string("config '") + SEAREQ_TEST_DATA_DIR + "/../../examples/paper.toml'");
  ASSERT_EQ(example.status, 0) << example.err;
  EXPECT_EQ(example.out, run_seareq("config --defaults").out);
}

TEST_F(ConfigCli, BadConfigExitsTwoWithOneLinePerProblemAndCreatesNothing) {
  const fs::path out = dir_ / "never";
  const fs::path file = write("bad.toml", "[robot]\nbody_mass_kg = -3.0\nwings = 2\n[slip.box]\nu_m_s = [3.0, 1.5]\n"
                                          "[sampling]\nmethod = \"halton\"\n[output]\ndir = \"" + out.string() + "\"\n");
  for (const std::string& extra : {std::string(), " -o '" + (dir_ / "never2").string() + "'"}) {
    const auto run = run_seareq("run '" + file.string() + "'" + extra);
    EXPECT_EQ(run.status, 2);
    EXPECT_EQ(run.out, "");
    const auto lines = lines_of(run.err);
    ASSERT_EQ(lines.size(), 4u) << run.err;
    const std::regex format("seareq: " + file.string() + ":[0-9]+:[0-9]+: key '[a-z_.0-9\\[\\]]+': .+; expected .+");
    for (const std::string& line : lines) EXPECT_TRUE(std::regex_match(line, format)) << line;
    EXPECT_NE(run.err.find(file.string() + ":2:16: key 'robot.body_mass_kg'"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(file.string() + ":3:1: key 'robot.wings': unknown key"), std::string::npos) << run.err;
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(dir_ / "never2"));
  const auto missing = run_seareq("run '" + (dir_ / "missing.toml").string() + "'");
  EXPECT_EQ(missing.status, 2);
  const auto syntax = run_seareq("run '" + write("syntax.toml", "[robot\n").string() + "'");
  EXPECT_EQ(syntax.status, 2);
  EXPECT_NE(syntax.err.find("syntax.toml:1:"), std::string::npos) << syntax.err;
}

TEST_F(ConfigCli, RunWritesAResolvedConfigThatReproducesItByteForByte) {
  const fs::path out = dir_ / "out";
  const auto first = run_seareq("run '" + write("tiny.toml", tiny_config(out)).string() + "' --quiet --threads 2");
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_EQ(first.err, "");  // --quiet: no progress
  const fs::path copy = dir_ / "first";
  fs::copy(out, copy);
  // The resolved config, run again (one thread): every file but the manifest is the same, byte for byte.
  const auto second = run_seareq("run '" + (copy / "config.toml").string() + "' --threads 1");
  ASSERT_EQ(second.status, 0) << second.err;
  EXPECT_NE(second.err.find("slip+ideal_leg  12/12"), std::string::npos) << second.err;  // progress, not a terminal
  int compared = 0;
  for (const auto& entry : fs::directory_iterator(copy)) {
    const std::string name = entry.path().filename().string();
    if (name == "manifest.json" || name == "report.html") continue;  // the manifest holds times; the report is tested with item 4
    EXPECT_EQ(read(entry.path()), read(out / name)) << name;
    ++compared;
  }
  EXPECT_GE(compared, 5);

  const auto manifest = nlohmann::json::parse(read(out / "manifest.json"));
  EXPECT_EQ(manifest.at("seed").get<int>(), 3);
  EXPECT_EQ(manifest.at("threads").get<int>(), 1);
  EXPECT_EQ(manifest.at("config_fnv1a64").get<std::string>().size(), 16u);
  EXPECT_EQ(nlohmann::json::parse(read(copy / "manifest.json")).at("config_fnv1a64"), manifest.at("config_fnv1a64"));
  EXPECT_FALSE(manifest.at("seareq_version").get<std::string>().empty());
  EXPECT_FALSE(manifest.at("git_revision").get<std::string>().empty());
  EXPECT_TRUE(std::regex_match(manifest.at("start_utc").get<std::string>(),
                               std::regex("[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}Z")));
  EXPECT_EQ(manifest.at("counts").at("samples").get<int>(), 12);
  EXPECT_GE(manifest.at("stages").size(), 3u);
  for (const auto& stage : manifest.at("stages")) EXPECT_GE(stage.at("wall_s").get<double>(), 0.0);
}

// Issue 7 item 1: the same config into the same directory with 1, 2 and 7 threads gives the same files, byte
// for byte, the report and the resolved config included; only the manifest's times and thread count differ.
TEST_F(ConfigCli, EveryResultFileIsByteIdenticalForAnyThreadCount) {
  const fs::path out = dir_ / "out";
  std::string config = tiny_config(out);
  config.replace(config.find("n = 12"), 6, "n = 40");  // enough samples for several leg-ok ones
  const fs::path file = write("tiny.toml", config);
  std::vector<fs::path> runs;
  for (int threads : {1, 2, 7}) {
    const auto run = run_seareq("run '" + file.string() + "' --quiet --threads " + std::to_string(threads));
    ASSERT_EQ(run.status, 0) << run.err;
    runs.push_back(dir_ / ("threads-" + std::to_string(threads)));
    fs::rename(out, runs.back());
  }
  int compared = 0;
  for (const auto& entry : fs::directory_iterator(runs[0])) {
    const std::string name = entry.path().filename().string();
    for (std::size_t k = 1; k < runs.size(); ++k) {
      if (name == "manifest.json") {
        const auto a = nlohmann::json::parse(read(entry.path())), b = nlohmann::json::parse(read(runs[k] / name));
        EXPECT_EQ(a.at("counts"), b.at("counts"));
        EXPECT_EQ(a.at("config_fnv1a64"), b.at("config_fnv1a64"));
      } else {
        EXPECT_EQ(read(entry.path()), read(runs[k] / name)) << name << " differs with " << runs[k].filename();
      }
    }
    ++compared;
  }
  EXPECT_EQ(compared, 13);  // samples, two rounds and their frontiers, requirements, config, manifest, three figure data, report, marker
  const auto counts = nlohmann::json::parse(read(runs[0] / "manifest.json")).at("counts");
  EXPECT_GE(counts.at("leg").value("ok", 0), 3) << counts;
}

TEST_F(ConfigCli, TimingsAddAStageTableToTheSummary) {
  const fs::path out = dir_ / "out";
  const auto run = run_seareq("run '" + write("tiny.toml", tiny_config(out)).string() + "' --quiet --timings");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto table = run.out.find("timings (CPU: all threads together):");
  ASSERT_NE(table, std::string::npos) << run.out;
  for (const std::string stage : {"sample", "slip+ideal_leg", "round I", "round II", "write results", "report"}) {
    EXPECT_NE(run.out.find("\n  " + stage + " ", table), std::string::npos) << stage << " in\n" << run.out;
  }
  EXPECT_EQ(run_seareq("run '" + (dir_ / "tiny.toml").string() + "' --quiet").out.find("timings"), std::string::npos);
  // The manifest always has them, with trials per second for the stages that run trials.
  const auto manifest = nlohmann::json::parse(read(out / "manifest.json"));
  for (const auto& stage : manifest.at("stages")) {
    EXPECT_GE(stage.at("cpu_s").get<double>(), 0.0) << stage;
    EXPECT_EQ(stage.contains("trials_per_s"), stage.at("trials").get<long>() > 0) << stage;
  }
}

// Issue 17: the key reference is printed from the key table and is the checked-in docs/config.md.
TEST_F(ConfigCli, MarkdownIsTheCheckedInKeyReference) {
  const auto markdown = run_seareq("config --markdown");
  ASSERT_EQ(markdown.status, 0) << markdown.err;
  EXPECT_EQ(markdown.out, read(fs::path(SEAREQ_TEST_DATA_DIR) / "../../docs/config.md"));
  EXPECT_EQ(run_seareq("config --markdown --defaults").status, 2);
}

// Issue 12: a directory or a device given as the config is a clear error, exit 2, nothing written.
TEST_F(ConfigCli, ADirectoryOrDeviceAsConfigExitsTwo) {
  for (const std::string& path : {dir_.string(), std::string("/dev/zero")}) {
    const auto run = run_seareq("run '" + path + "' -o '" + (dir_ / "never").string() + "'");
    EXPECT_EQ(run.status, 2) << path;
    EXPECT_NE(run.err.find(path + ":1:1: not a regular file; expected a readable TOML file"), std::string::npos)
        << run.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "never"));
}

}  // namespace
