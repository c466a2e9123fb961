// The journal of a leg-design study (issue 16, pipeline.cpp's PrefixedStore): every design point's inner run
// stores its stages under "round legs leg P: " (P its grid index), so that a resume takes back each leg's own
// chunks and never the outer study's, whose stage names and index ranges the inner runs share ("slip+ideal_leg"
// [0, n), "round I" [0, …)), nor another leg's. Checked by resuming from journals that hold the outer study's
// chunks alone, or every chunk but one leg's: the results are an uninterrupted run's, text for text.
#include <gtest/gtest.h>

#include <set>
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

// What the results files say of a study: requirements.json and the leg-design round's CSV.
std::string written(const study::StudyResult& r) {
  std::ostringstream out;
  out << requirements_json(r).dump(1) << '\n';
  write_round_csv(out, r.rounds.at(1), r.config);
  return out.str();
}

// The files of a run with the journal `store`.
std::string run_with(const study::StudyConfig& config, MemoryStore& store) {
  study::RunOptions options;
  options.journal = &store;
  return written(study::run_study(config, options));
}

const std::string kLeg = "round legs leg ";

TEST(DesignJournal, EveryLegsInnerStagesAreStoredUnderItsOwnName) {
  MemoryStore store;
  study::RunOptions options;
  options.journal = &store;
  const study::StudyResult r = study::run_study(test::small_design_study(), options);
  ASSERT_EQ(r.rounds.at(1).design_points.size(), 4u);
  std::set<std::string> outer;
  for (const auto& [key, data] : store.chunks) {
    const std::string& stage = std::get<0>(key);
    if (stage.rfind(kLeg, 0) != 0) outer.insert(stage.rfind("round I frontier line ", 0) == 0 ? "round I frontier" : stage);
    else EXPECT_EQ(stage.find("actuator envelope"), std::string::npos) << "a leg runs no envelope of its own";
  }
  EXPECT_EQ(outer, (std::set<std::string>{"sample", "slip+ideal_leg", "round I", "round I frontier", "actuator envelope"}));
  for (int p = 0; p < 4; ++p) {
    const std::string prefix = kLeg + std::to_string(p) + ": ";
    ASSERT_EQ(store.chunks.count({prefix + "slip+ideal_leg", 0, 12}), 1u) << prefix;
    EXPECT_EQ(store.chunks.count({prefix + "sample", 0, 1}), 0u) << "a leg runs on the study's own design";
    // Same stage, same index range, other trials: only the name keeps them apart.
    EXPECT_NE(store.chunks.at({prefix + "slip+ideal_leg", 0, 12}), store.chunks.at({"slip+ideal_leg", 0, 12}))
        << prefix;
    long round_i = 0;
    for (const auto& [key, data] : store.chunks) round_i += std::get<0>(key) == prefix + "round I";
    EXPECT_GT(round_i, 0) << prefix << ": the repeated round I";
  }
}

TEST(DesignJournal, AResumeFromTheOuterStudysChunksRunsEveryLegAgain) {
  const study::StudyConfig config = test::small_design_study();
  MemoryStore full;
  const std::string plain = run_with(config, full);
  MemoryStore outer;  // a run killed as the design round began
  for (const auto& [key, data] : full.chunks)
    if (std::get<0>(key).rfind(kLeg, 0) != 0) outer.chunks[key] = data;
  const long stored = static_cast<long>(outer.chunks.size());
  EXPECT_EQ(run_with(config, outer), plain);
  EXPECT_EQ(outer.hits, stored) << "only the outer study's own stages came from the journal";
  EXPECT_EQ(outer.chunks.size(), full.chunks.size());
}

TEST(DesignJournal, AResumeMissingOneLegRunsThatLegAlone) {
  const study::StudyConfig config = test::small_design_study();
  MemoryStore full;
  const std::string plain = run_with(config, full);
  MemoryStore all_but_two;  // leg 2's chunks lost (a kill inside it keeps none of its later stages either)
  long missing = 0;
  for (const auto& [key, data] : full.chunks) {
    if (std::get<0>(key).rfind(kLeg + "2: ", 0) == 0) ++missing;
    else all_but_two.chunks[key] = data;
  }
  ASSERT_GT(missing, 0);
  EXPECT_EQ(run_with(config, all_but_two), plain);
  EXPECT_EQ(all_but_two.puts, missing) << "leg 2's stages alone were run again";
  EXPECT_EQ(all_but_two.hits, static_cast<long>(full.chunks.size()) - missing);
}

}  // namespace
}  // namespace seareq::io
