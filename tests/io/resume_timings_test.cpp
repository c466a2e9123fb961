// --timings of a resumed run (issue 16): a stage whose chunks a resume read back from its journal shows
// '(stored)' instead of a trial rate, which would measure the journal, not the trials; so do the round stages
// (grid, frontier, a leg-design round's inner runs) and the actuator envelope, not only the first two stages.
// The journal is a table in memory (support/memory_store.hpp), filled by an uninterrupted run of a study with
// every kind of stage (support/small_design_study.hpp).
#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>

#include "seareq/io/config.hpp"
#include "seareq/io/results.hpp"
#include "seareq/study/pipeline.hpp"
#include "support/memory_store.hpp"
#include "support/small_design_study.hpp"

namespace seareq::io {
namespace {

using test::MemoryStore;

study::StudyResult run_with(MemoryStore& store) {
  study::RunOptions options;
  options.journal = &store;
  return study::run_study(test::small_design_study(), options);
}

// Every stage's from_store, by name.
std::map<std::string, bool> stored_by_stage(const study::StudyResult& r) {
  std::map<std::string, bool> stored;
  for (const study::StageTiming& t : r.timings) stored[t.stage] = t.from_store;
  return stored;
}

const std::map<std::string, bool> kNoneStored{{"sample", false},           {"slip+ideal_leg", false},
                                              {"round I", false},          {"round I frontier", false},
                                              {"round legs (leg design)", false}, {"actuator envelope", false}};

TEST(ResumeTimings, AFreshRunHasNoStoredStage) {
  MemoryStore store;
  EXPECT_EQ(stored_by_stage(run_with(store)), kNoneStored);
  EXPECT_EQ(store.hits, 0);
}

TEST(ResumeTimings, EveryStageOfAResumeFromAWholeJournalIsStored) {
  MemoryStore store;
  const study::StudyResult first = run_with(store);
  const study::StudyResult resumed = run_with(store);
  std::map<std::string, bool> all_stored = kNoneStored;
  for (auto& [stage, stored] : all_stored) stored = true;
  EXPECT_EQ(stored_by_stage(resumed), all_stored);
  // What --timings prints: every stage with trials says '(stored)' and gives no rate.
  std::ostringstream text;
  print_timings(text, resumed.timings);
  std::istringstream lines(text.str());
  int stored_lines = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.find("round I ") != std::string::npos || line.find("round legs") != std::string::npos ||
        line.find("actuator envelope") != std::string::npos) {
      EXPECT_NE(line.find("(stored)"), std::string::npos) << line;
      ++stored_lines;
    }
  }
  EXPECT_EQ(stored_lines, 4) << text.str();  // round I, its frontier, the leg design, the envelope
  std::ostringstream fresh;
  print_timings(fresh, first.timings);
  EXPECT_EQ(fresh.str().find("(stored)"), std::string::npos) << fresh.str();
}

// A run killed as round I began: its journal holds the design and stages 2–3 only, so only they are stored.
TEST(ResumeTimings, OnlyTheStagesTheJournalHeldAreStored) {
  MemoryStore full;
  run_with(full);
  MemoryStore first_stages;
  for (const auto& [key, data] : full.chunks) {
    const std::string& stage = std::get<0>(key);
    if (stage == "sample" || stage == "slip+ideal_leg") first_stages.chunks[key] = data;
  }
  std::map<std::string, bool> expected = kNoneStored;
  expected["sample"] = expected["slip+ideal_leg"] = true;
  EXPECT_EQ(stored_by_stage(run_with(first_stages)), expected);
}

}  // namespace
}  // namespace seareq::io
