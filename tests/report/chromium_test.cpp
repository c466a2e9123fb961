// The report as a user sees it (issue 6, item 6): a tiny study's results rendered by headless Chromium. The
// rendered DOM must hold every figure with all its data (counted against the result files), and the
// screenshot must be a PNG.
#include "support/files.hpp"
#include "support/small_study.hpp"
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "seareq/io/figure_data.hpp"
#include "seareq/io/results.hpp"
#include "seareq/report/report.hpp"
#include "seareq/study/pipeline.hpp"

namespace seareq::report {
namespace {

namespace fs = std::filesystem;
constexpr const char* kChromium = "/usr/bin/chromium";

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

std::size_t data_rows(const fs::path& csv) { return count(test::read_file(csv), "\n") - 1; }

// The paper's study made tiny: N = 20 samples, 3 × 3 grids.
fs::path tiny_results(const fs::path& dir) {
  const study::StudyResult result = study::run_study(test::small_paper_study(20));
  io::write_results(result, dir);
  io::write_figure_data(result, dir);
  write_report(dir);
  return dir;
}

// Runs chromium with a fresh profile; returns its exit status.
int chromium(const fs::path& profile, const std::string& args, const fs::path& stdout_file) {
  std::string cmd = kChromium;
  cmd.append(" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking"
             " --disable-component-update --disable-sync --user-data-dir=");
  cmd.append(profile.string()).append(" ").append(args).append(" > ").append(stdout_file.string()).append(" 2>/dev/null");
  return std::system(cmd.c_str());
}

TEST(Chromium, RendersEveryFigureWithItsData) {
  if (!fs::exists(kChromium)) GTEST_SKIP() << kChromium << " is absent (Debian package chromium, scripts/setup.sh)";
  const fs::path work = fs::temp_directory_path() / "seareq_chromium_test";
  fs::remove_all(work);
  const fs::path dir = tiny_results(work / "results");
  const std::string url = "file://" + fs::absolute(dir / "report.html").string();

  ASSERT_EQ(chromium(work / "profile-dom", "--dump-dom " + url, work / "dom.html"), 0);
  const std::string dom = test::read_file(work / "dom.html");
  ASSERT_GT(dom.size(), 1000u) << "empty DOM";
  ASSERT_NE(dom.find("id=\"requirement-table\""), std::string::npos);

  // Heatmaps: one cell per grid point of each round file.
  const nlohmann::json req = nlohmann::json::parse(test::read_file(dir / "requirements.json"));
  int rounds_ran = 0;
  for (const nlohmann::json& r : req.at("rounds")) {
    if (!r.at("ran").get<bool>()) continue;
    ++rounds_ran;
    const std::string name = r.at("name").get<std::string>();
    const std::size_t grid = data_rows(dir / r.at("file").get<std::string>());
    EXPECT_EQ(grid, 9u);
    EXPECT_NE(dom.find("id=\"heatmap-" + name + "\""), std::string::npos) << name;
    std::size_t cells = 0;
    for (std::size_t p = dom.find("class=\"cell\""); p != std::string::npos; p = dom.find("class=\"cell\"", p + 1))
      if (dom.compare(dom.find("data-round=", p), 13 + name.size(), "data-round=\"" + name + "\"") == 0) ++cells;
    EXPECT_EQ(cells, grid) << "round " << name;
  }
  EXPECT_GE(rounds_ran, 1);
  std::size_t chosen = 0, pareto = 0;
  for (const nlohmann::json& r : req.at("rounds")) {
    if (!r.at("ran").get<bool>()) continue;
    chosen += r.at("chosen").is_null() ? 0 : 1;
    pareto += r.at("pareto").size();
  }
  EXPECT_EQ(count(dom, "class=\"chosen\""), chosen);
  EXPECT_EQ(count(dom, "class=\"pareto\""), pareto);

  // Coverage: six panels, each one point per row of samples.csv.
  const std::size_t samples = data_rows(dir / "samples.csv");
  EXPECT_EQ(samples, 20u);
  EXPECT_NE(dom.find("id=\"coverage\""), std::string::npos);
  EXPECT_EQ(count(dom, "class=\"sample\""), 6 * samples);

  // Trajectories: an ideal and several SEA polylines for the typical and the worst sample.
  EXPECT_NE(dom.find("id=\"trajectories\""), std::string::npos);
  const std::size_t sea = count(dom, "class=\"trajectory sea\"");
  EXPECT_EQ(count(dom, "class=\"trajectory ideal\""), 2u);
  EXPECT_EQ(sea, 2u * 3u);  // three ωn of the 3 × 3 round I, per sample
  EXPECT_EQ(count(dom, "data-role=\"typical\""), 1u + sea / 2 + 1u);  // panel, SEA lines, ideal line
  EXPECT_EQ(count(dom, "data-role=\"worst\""), 1u + sea / 2 + 1u);

  // Torque–speed: per joint one point per row of joints.csv, and the envelope.
  const std::size_t instants = data_rows(dir / "joints.csv");
  EXPECT_GT(instants, 0u);
  for (const char* joint : {"ankle", "knee", "hip"}) {
    EXPECT_EQ(count(dom, std::string("class=\"point\" data-joint=\"") + joint + "\""), instants) << joint;
  }
  EXPECT_EQ(count(dom, "class=\"envelope\" x="), 3u);
  EXPECT_EQ(dom.find("<script"), std::string::npos);

  // Screenshot: a non-empty PNG.
  const fs::path png = work / "report.png";
  ASSERT_EQ(chromium(work / "profile-shot", "--screenshot=" + png.string() + " --window-size=1400,4000 " + url,
                     work / "shot.log"),
            0);
  ASSERT_TRUE(fs::exists(png));
  const std::string bytes = test::read_file(png);
  ASSERT_GT(bytes.size(), 10000u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

}  // namespace
}  // namespace seareq::report
