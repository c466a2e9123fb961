// Issue 11 item 4: a point whose verdict is decided by failed SEA runs is flagged with their sample ids, in the
// frontier file, requirements.json and the summary. The case is made with a step budget that the stiffest SEA
// point's runs exceed for some samples (a failed run holds its last position, docs/method.md §5) while every
// run at the reference corner stays within it.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "seareq/core/error.hpp"
#include "seareq/core/units.hpp"
#include "seareq/io/results.hpp"
#include "seareq/study/frontier.hpp"
#include "support/files.hpp"
#include "support/small_study.hpp"

namespace seareq::io {
namespace {

namespace fs = std::filesystem;

TEST(FailedRuns, AVerdictDecidedByFailedRunsIsFlaggedWithTheirSampleIds) {
  study::StudyConfig c = test::small_paper_study(40, 5);
  c.rounds.resize(1);
  c.frontier.bootstrap_resamples = 0;
  const study::StudyResult probe = study::run_study(c);
  ASSERT_GE(probe.ok_ids.size(), 6u);
  // Steps per sample at the reference corner (10 Hz, ξ = 0.3) and at the most demanding one (60 Hz, ξ = 1).
  const auto steps_at = [&](double omega_n_hz, double xi) {
    std::vector<long> steps;
    const actuator::SeaParams sea{hz_to_rad_s(omega_n_hz), xi, 100.0, 5.0};
    for (int id : probe.ok_ids) {
      const study::SampleOutcome& o = probe.outcomes[static_cast<std::size_t>(id - 1)];
      steps.push_back(sim::run_sea_leg(c.leg, {sea, sea, c.sea_initial, false}, o.params, o.slip, o.leg).steps);
    }
    std::sort(steps.begin(), steps.end());
    return steps;
  };
  const std::vector<long> reference = steps_at(10.0, 0.3), stiff = steps_at(60.0, 1.0);
  // A budget the reference corner's runs all stay within, lowered until failed runs decide a verdict (at the
  // stiff corner a run that stops late holds a position close to the ideal's, so it needs to stop early enough).
  study::StudyResult r;
  long budget = 0;
  int flagged_points = 0;
  for (const double quantile : {0.5, 0.3, 0.15, 0.0}) {
    budget = std::max(reference.back() + 1, stiff[static_cast<std::size_t>(quantile * static_cast<double>(stiff.size() - 1))] - 1);
    c.leg.sea_tolerances.max_steps = budget;
    r = study::run_study(c);
    flagged_points = 0;
    for (const auto& l : r.rounds[0].frontier)
      for (const auto& e : l.points) flagged_points += e.decided_by_failed;
    if (flagged_points > 0) break;
  }
  ASSERT_LT(reference.back(), budget) << "the reference corner's runs must stay within the budget";
  const study::RoundResult& round = r.rounds[0];
  const double threshold = round.requirement.threshold_m;

  int flagged = 0;
  std::string expected_cell;  // "value:id id" of the first flagged point of the first line that has one
  std::size_t expected_line = 0;
  for (std::size_t l = 0; l < round.frontier.size(); ++l) {
    for (const study::LineEvaluation& e : round.frontier[l].points) {
      if (!e.decided_by_failed) continue;
      ASSERT_FALSE(e.failed_ids.empty());
      // Independently: with the failed runs the verdict is one, without them the other.
      std::vector<double> kept;
      for (std::size_t s = 0; s < r.ok_ids.size(); ++s)
        if (std::find(e.failed_ids.begin(), e.failed_ids.end(), r.ok_ids[s]) == e.failed_ids.end())
          kept.push_back(e.per_sample_rmse_m[s]);
      EXPECT_NE(study::statistic_of(study::Statistic::pooled, e.per_sample_rmse_m) <= threshold,
                study::statistic_of(study::Statistic::pooled, kept) <= threshold);
      if (flagged++ == 0) {
        expected_line = l;
        expected_cell.append(format_number(e.value)).append(":");
        for (std::size_t k = 0; k < e.failed_ids.size(); ++k)
          expected_cell.append(k ? " " : "").append(std::to_string(e.failed_ids[k]));
      }
    }
  }
  ASSERT_GT(flagged, 0) << "budget " << budget << " flagged no verdict";
  EXPECT_EQ(flagged, flagged_points);

  const fs::path out = fs::temp_directory_path() / std::string("seareq-failed-runs-").append(std::to_string(::getpid()));
  fs::remove_all(out);
  write_results(r, out);
  const auto rows = test::lines_of(test::read_file(out / "round-I-frontier.csv"));
  ASSERT_EQ(rows.size(), round.frontier.size() + 1);
  const std::string& row = rows[expected_line + 1];
  EXPECT_EQ(row.substr(row.rfind(',') + 1).rfind(expected_cell, 0), 0u) << row << " vs " << expected_cell;
  const nlohmann::json req = nlohmann::json::parse(test::read_file(out / "requirements.json"));
  int in_json = 0;
  for (const auto& rj : req["rounds"])
    for (const auto& line : rj["frontier"]) in_json += static_cast<int>(line["decided_by_failed_runs"].size());
  EXPECT_EQ(in_json, flagged);
  std::ostringstream summary;
  print_summary(summary, r, 0.0);
  const std::string count = std::to_string(flagged).append(" verdicts decided by failed runs (");
  const std::string ids = std::string(": samples ").append(expected_cell.substr(expected_cell.find(':') + 1));
  EXPECT_NE(summary.str().find(count), std::string::npos) << summary.str();
  EXPECT_NE(summary.str().find(ids), std::string::npos) << summary.str();
  fs::remove_all(out);
}

}  // namespace
}  // namespace seareq::io
