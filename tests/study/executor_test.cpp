// The chunked executor's journal path (issue 16 item 2) at the study level: a study that takes some or all of
// its chunks from a ChunkStore ends with the very result of a study that ran them, and a stop leaves only whole
// chunks in the store. (Ranks: tests/apps/ranks_test.sh; the SQLite store: tests/io/journal_test.cpp.)
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>

#include "seareq/study/executor.hpp"
#include "seareq/study/pipeline.hpp"
#include "support/memory_store.hpp"
#include "support/small_study.hpp"

namespace seareq::study {
namespace {

using test::MemoryStore;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same_vector(const std::vector<double>& a, const std::vector<double>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_TRUE(same_bits(a[k], b[k])) << what << " [" << k << "]";
}

// Everything the result files are written from, bit for bit (timings aside).
void expect_same_result(const StudyResult& a, const StudyResult& b) {
  expect_same_vector(a.samples.values, b.samples.values, "design");
  EXPECT_EQ(a.samples.levels, b.samples.levels);
  EXPECT_EQ(a.samples.seed_out, b.samples.seed_out);
  ASSERT_EQ(a.outcomes.size(), b.outcomes.size());
  for (std::size_t k = 0; k < a.outcomes.size(); ++k) {
    const SampleOutcome &x = a.outcomes[k], &y = b.outcomes[k];
    ASSERT_EQ(x.id, y.id);
    EXPECT_EQ(x.slip.status, y.slip.status);
    EXPECT_TRUE(same_bits(x.slip.k_opt_n_per_m, y.slip.k_opt_n_per_m)) << x.id;
    EXPECT_TRUE(same_bits(x.slip.symmetry_error, y.slip.symmetry_error)) << x.id;
    EXPECT_EQ(x.leg.status, y.leg.status);
    EXPECT_EQ(x.leg.steps, y.leg.steps);
    EXPECT_TRUE(same_bits(x.leg.stance_time_s, y.leg.stance_time_s)) << x.id;
    EXPECT_TRUE(same_bits(x.leg.envelope.peak_torque_nm[1], y.leg.envelope.peak_torque_nm[1])) << x.id;
    ASSERT_EQ(x.leg.trajectory.size(), y.leg.trajectory.size());
    for (std::size_t i = 0; i < x.leg.trajectory.size(); ++i) {
      ASSERT_TRUE(same_bits(x.leg.trajectory[i].hip_y_m, y.leg.trajectory[i].hip_y_m)) << x.id;
      ASSERT_TRUE(same_bits(x.leg.trajectory[i].power_w[2], y.leg.trajectory[i].power_w[2])) << x.id;
    }
  }
  EXPECT_EQ(a.ok_ids, b.ok_ids);
  ASSERT_EQ(a.rounds.size(), b.rounds.size());
  for (std::size_t r = 0; r < a.rounds.size(); ++r) {
    const RoundResult &x = a.rounds[r], &y = b.rounds[r];
    ASSERT_EQ(x.grid.size(), y.grid.size());
    for (std::size_t p = 0; p < x.grid.size(); ++p) {
      expect_same_vector(x.grid[p].per_sample_rmse_m, y.grid[p].per_sample_rmse_m, "grid");
      EXPECT_EQ(x.grid[p].failed_ids, y.grid[p].failed_ids);
    }
    expect_same_vector(x.reference_per_sample_rmse_m, y.reference_per_sample_rmse_m, "reference");
    ASSERT_EQ(x.frontier.size(), y.frontier.size());
    for (std::size_t l = 0; l < x.frontier.size(); ++l) {
      const FrontierLine &u = x.frontier[l], &v = y.frontier[l];
      EXPECT_EQ(u.status, v.status);
      EXPECT_TRUE(same_bits(u.crossing, v.crossing)) << x.spec.name << " line " << l;
      EXPECT_TRUE(same_bits(u.ci95_lo, v.ci95_lo)) << x.spec.name << " line " << l;
      EXPECT_EQ(u.refine_evaluations, v.refine_evaluations);
      ASSERT_EQ(u.points.size(), v.points.size());
      for (std::size_t i = 0; i < u.points.size(); ++i) {
        EXPECT_TRUE(same_bits(u.points[i].value, v.points[i].value));
        expect_same_vector(u.points[i].per_sample_rmse_m, v.points[i].per_sample_rmse_m, "refinement");
      }
    }
    EXPECT_EQ(x.point.line, y.point.line);
    EXPECT_TRUE(same_bits(x.point.demand, y.point.demand));
  }
}

// N = 300 with 3 × 3 grids: stages 2 and 3 in two chunks, every round and frontier in one.
StudyConfig study() { return test::small_paper_study(300); }

TEST(TrialExecutor, AStudyFromItsOwnJournalIsTheStudyAndRunsNothing) {
  MemoryStore store;
  RunOptions options;
  options.journal = &store;
  const StudyResult first = run_study(study(), options);
  EXPECT_EQ(store.hits, 0);
  EXPECT_GE(store.puts, 2 + 1 + 4);  // the design, two chunks of samples, at least one per round
  EXPECT_EQ(store.chunks.count({"slip+ideal_leg", 256, 300}), 1u);
  const StudyResult plain = run_study(study());
  expect_same_result(first, plain);

  // Everything from the store: every lookup hits, nothing is stored again.
  const long puts = store.puts;
  const StudyResult replayed = run_study(study(), options);
  EXPECT_EQ(store.puts, puts);
  EXPECT_EQ(store.hits, store.finds - store.hits) << "every chunk of the second run came from the store";
  expect_same_result(replayed, plain);
}

TEST(TrialExecutor, AStudyMissingSomeChunksRunsOnlyThoseAndEndsTheSame) {
  MemoryStore full;
  RunOptions options;
  options.journal = &full;
  const StudyResult plain = run_study(study(), options);
  MemoryStore half;  // every other chunk, as a run killed part-way (in any order) would leave
  int k = 0;
  for (const auto& [key, data] : full.chunks)
    if (k++ % 2 == 0) half.chunks[key] = data;
  options.journal = &half;
  const StudyResult resumed = run_study(study(), options);
  EXPECT_EQ(half.hits, static_cast<long>((full.chunks.size() + 1) / 2));
  EXPECT_EQ(half.chunks.size(), full.chunks.size());
  for (const auto& [key, data] : full.chunks) expect_same_vector(half.chunks.at(key), data, std::get<0>(key));
  expect_same_result(resumed, plain);
}

TEST(TrialExecutor, AStopLeavesWholeChunksThatAResumeCompletes) {
  const StudyResult plain = run_study(study());
  for (long stop_after : {1, 5}) {  // after the design; after the fifth chunk (in round I)
    std::atomic<bool> stop{false};
    MemoryStore store;
    store.stop = &stop;
    store.stop_after = stop_after;
    RunOptions options;
    options.journal = &store;
    options.cancel = &stop;
    EXPECT_THROW(run_study(study(), options), Cancelled) << stop_after;
    EXPECT_EQ(store.puts, stop_after) << "the stop takes effect at the next chunk";
    stop.store(false);
    store.stop = nullptr;
    const StudyResult resumed = run_study(study(), options);
    EXPECT_EQ(store.hits, stop_after);
    expect_same_result(resumed, plain);
  }
}

TEST(TrialExecutor, RecordsComeBackInIndexOrderWithTheirLengths) {
  MemoryStore store;
  const TrialExecutor executor({nullptr, {}, &store});
  std::vector<double> squares(10, 0.0);
  executor.run(
      "squares", 10, 4, [&](long k) { squares[k] = static_cast<double>(k * k); },
      [&](long k, Packer& p) { p.put_vector(std::vector<double>(static_cast<std::size_t>(k % 3), squares[k])); },
      [](long, Unpacker&) { FAIL() << "nothing to unpack without ranks or stored chunks"; });
  ASSERT_EQ(store.chunks.size(), 3u);  // [0, 4), [4, 8), [8, 10)
  const std::vector<double>& last = store.chunks.at({"squares", 8, 10});
  // index 8: 2 values of 64, index 9: none; each record = its length, then (vector length, values).
  EXPECT_EQ(last, (std::vector<double>{3, 2, 64, 64, 1, 0}));
  std::vector<double> again(10, -1.0);
  executor.run(
      "squares", 10, 4, [](long) { FAIL() << "a stored chunk is not run again"; }, [](long, Packer&) {},
      [&](long k, Unpacker& u) {
        const std::vector<double> v = u.get_vector();
        again[k] = v.empty() ? static_cast<double>(k * k) : v.front();
      });
  EXPECT_EQ(again, squares);
}

}  // namespace
}  // namespace seareq::study
