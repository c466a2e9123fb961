// IHS against the published outputs of Burkardt's reference implementation (docs/method.md §2), exactly, and the
// Latin-hypercube property over many (dims, n, duplication, seed).
#include "seareq/sampling/ihs.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <vector>

#include "seareq/core/error.hpp"
#include "seareq/sampling/metrics.hpp"
#include "ihs_reference.hpp"

namespace seareq::sampling {
namespace {

constexpr std::int64_t kReferenceSeed = 17;
constexpr int kReferenceDuplication = 5;

TEST(IhsLevels, ReproducesPublishedTwoDimensionalDesign) {
  MinimalStandardRng rng(kReferenceSeed);
  const std::vector<int> levels = ihs_levels(2, 10, kReferenceDuplication, rng);
  const std::vector<int> expected{10, 8, 8, 2, 7, 5, 9, 9, 6, 10, 5, 7, 2, 6, 4, 4, 3, 1, 1, 3};
  EXPECT_EQ(levels, expected);
  EXPECT_EQ(rng.seed(), 1207526547);
  const SpacingMetrics metrics = spacing_metrics(std::span<const int>(levels), 2);
  EXPECT_NEAR(metrics.mean_min_dist, 2.612355, 1e-6);
  EXPECT_NEAR(metrics.std_min_dist, 0.646017, 1e-6);
}

// A stop flag that stays false changes nothing; one already set ends the draw with no design (what a signal
// handler relies on to stop a long draw).
TEST(IhsLevels, StopFlagEndsTheDrawAndAnUnsetFlagChangesNothing) {
  MinimalStandardRng plain_rng(kReferenceSeed);
  const std::vector<int> plain = ihs_levels(4, 300, kReferenceDuplication, plain_rng);
  std::atomic<bool> stop{false};
  MinimalStandardRng watched_rng(kReferenceSeed);
  EXPECT_EQ(ihs_levels(4, 300, kReferenceDuplication, watched_rng, &stop), plain);
  EXPECT_EQ(watched_rng.seed(), plain_rng.seed());
  stop = true;
  MinimalStandardRng stopped_rng(kReferenceSeed);
  EXPECT_TRUE(ihs_levels(4, 300, kReferenceDuplication, stopped_rng, &stop).empty());
}

struct PublishedSpacing {
  int dims;
  int n;
  double mean_min_dist;
  double std_min_dist;  // negative: not published
};

class IhsPublishedSpacing : public ::testing::TestWithParam<PublishedSpacing> {};

TEST_P(IhsPublishedSpacing, MatchesReferenceTo1e6) {
  const PublishedSpacing& ref = GetParam();
  MinimalStandardRng rng(kReferenceSeed);
  const std::vector<int> levels = ihs_levels(ref.dims, ref.n, kReferenceDuplication, rng);
  ASSERT_TRUE(is_latin_hypercube(levels, ref.dims));
  const SpacingMetrics metrics = spacing_metrics(std::span<const int>(levels), ref.dims);
  EXPECT_NEAR(metrics.mean_min_dist, ref.mean_min_dist, 1e-6);
  if (ref.std_min_dist >= 0.0) {
    EXPECT_NEAR(metrics.std_min_dist, ref.std_min_dist, 1e-6);
  }
}

INSTANTIATE_TEST_SUITE_P(Burkardt, IhsPublishedSpacing,
                         ::testing::Values(PublishedSpacing{2, 10, 2.612355, 0.646017},
                                           PublishedSpacing{3, 10, 4.250730, 0.381952},
                                           PublishedSpacing{4, 10, 5.166268, 0.823054},
                                           PublishedSpacing{2, 20, 3.939912, -1.0},
                                           PublishedSpacing{2, 40, 5.416262, -1.0},
                                           PublishedSpacing{2, 80, 7.629518, -1.0},
                                           PublishedSpacing{2, 160, 11.037531, -1.0}),
                         [](const ::testing::TestParamInfo<PublishedSpacing>& param_info) {
                           // Appending avoids GCC 12's -Wrestrict false positive on "literal" + std::string.
                           std::string name = "M";
                           name += std::to_string(param_info.param.dims);
                           name += "_N";
                           name += std::to_string(param_info.param.n);
                           return name;
                         });

TEST(IhsLevels, IsALatinHypercubeForManyCases) {
  // A deterministic sweep (no global RNG); every failure names its case so it can be replayed.
  int cases = 0;
  for (int dims : {1, 2, 3, 4, 7}) {
    for (int n : {1, 2, 3, 5, 10, 17, 31}) {
      for (int duplication : {1, 2, 5}) {
        for (std::int64_t seed : {std::int64_t{1}, std::int64_t{17}, std::int64_t{123456789},
                                  std::int64_t{2147483646}}) {
          MinimalStandardRng rng(seed);
          const std::vector<int> levels = ihs_levels(dims, n, duplication, rng);
          EXPECT_EQ(levels.size(), static_cast<std::size_t>(n) * dims);
          EXPECT_TRUE(is_latin_hypercube(levels, dims))
              << "dims=" << dims << " n=" << n << " duplication=" << duplication << " seed=" << seed;
          ++cases;
        }
      }
    }
  }
  EXPECT_EQ(cases, 5 * 7 * 3 * 4);
}

TEST(IhsLevels, EqualsTheBruteForceConstructionBitForBit) {
  // The grid only skips work: every (dims, n, duplication, seed) must give the reference's levels and seed out.
  // Small n exercise the edge cases (n = 1, 2, a grid of one cell); larger n in 1–6 dims exercise the grid.
  int cases = 0;
  for (int dims : {1, 2, 3, 4, 5, 6}) {
    for (int n : {1, 2, 3, 4, 7, 16, 33, 64, 129}) {
      for (int duplication : {1, 2, 5}) {
        for (std::int64_t seed : {std::int64_t{17}, std::int64_t{987654321}}) {
          MinimalStandardRng fast(seed), reference(seed);
          const std::vector<int> levels = ihs_levels(dims, n, duplication, fast);
          ASSERT_EQ(levels, reference::ihs_levels_reference(dims, n, duplication, reference))
              << "dims=" << dims << " n=" << n << " duplication=" << duplication << " seed=" << seed;
          ASSERT_EQ(fast.seed(), reference.seed()) << "dims=" << dims << " n=" << n;
          ++cases;
        }
      }
    }
  }
  EXPECT_EQ(cases, 6 * 9 * 3 * 2);
}

TEST(IhsLevels, EqualsTheBruteForceConstructionForTheStudysBox) {
  // The study's case: 4 dimensions, duplication 5, its default N = 300, several seeds (the brute force is O(n³)).
  for (int n : {300}) {
    for (std::int64_t seed : {std::int64_t{17}, std::int64_t{2147483646}}) {
      MinimalStandardRng fast(seed), reference(seed);
      EXPECT_EQ(ihs_levels(4, n, 5, fast), reference::ihs_levels_reference(4, n, 5, reference))
          << "n=" << n << " seed=" << seed;
      EXPECT_EQ(fast.seed(), reference.seed());
    }
  }
}

// A step's candidates go to threads in blocks of 1024 and its dimensions are drawn at the same time from 8192
// coordinates on: cases that have both, in arenas of 1, 2 and 4 threads (more than this machine's cores, so that
// blocks finish out of order), give the brute force's design and seed out on every thread count.
TEST(IhsLevels, EqualsTheBruteForceConstructionOnAnyThreadCount) {
  struct Case {
    int dims, n, duplication;
  };
  const tbb::global_control allow(tbb::global_control::max_allowed_parallelism, 4);
  for (const Case c : {Case{2, 500, 20}, Case{3, 400, 10}, Case{4, 300, 5}}) {
    MinimalStandardRng reference_rng(17);
    const std::vector<int> reference = reference::ihs_levels_reference(c.dims, c.n, c.duplication, reference_rng);
    for (int threads : {1, 2, 4}) {
      tbb::task_arena arena(threads);
      MinimalStandardRng rng(17);
      std::vector<int> levels;
      arena.execute([&] { levels = ihs_levels(c.dims, c.n, c.duplication, rng); });
      EXPECT_EQ(levels, reference) << "dims=" << c.dims << " n=" << c.n << " threads=" << threads;
      EXPECT_EQ(rng.seed(), reference_rng.seed()) << "dims=" << c.dims << " n=" << c.n << " threads=" << threads;
    }
  }
}

TEST(IhsLevels, IsDeterministicAndSeedDependent) {
  MinimalStandardRng a(42), b(42), c(43);
  const auto levels_a = ihs_levels(3, 25, 5, a);
  EXPECT_EQ(levels_a, ihs_levels(3, 25, 5, b));
  EXPECT_EQ(a.seed(), b.seed());
  EXPECT_NE(levels_a, ihs_levels(3, 25, 5, c));
}

TEST(IhsLevels, DrawCountMatchesTheConstruction) {
  // dims draws for the first point, then dims · duplication · count draws for count = n − 1 … 2.
  const int dims = 3, n = 12, duplication = 4;
  MinimalStandardRng rng(99);
  ihs_levels(dims, n, duplication, rng);
  long draws = dims;
  for (int count = n - 1; count >= 2; --count) draws += static_cast<long>(dims) * duplication * count;
  std::int32_t seed = 99;
  for (long i = 0; i < draws; ++i) seed = minimal_standard_step(seed);
  EXPECT_EQ(rng.seed(), seed);
}

TEST(IhsLevels, RejectsBadArgumentsNamingTheKey) {
  MinimalStandardRng rng(1);
  const auto key_of = [&](int dims, int n, int duplication) {
    try {
      ihs_levels(dims, n, duplication, rng);
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string("no error");
  };
  EXPECT_EQ(key_of(0, 10, 5), "dims");
  EXPECT_EQ(key_of(2, 0, 5), "n");
  EXPECT_EQ(key_of(2, 10, 0), "duplication");
  EXPECT_EQ(key_of(2, 30000, 1 << 12), "duplication");  // 2.4e8 candidate coordinates at once
  EXPECT_EQ(key_of(2, 1 << 20, 1), "n");
  EXPECT_EQ(key_of(4, 23172, 1), "n");  // squared distances would overflow 32 bits (checked before any work)
  // The work bound (issue 12): duplication · n² · dims ≤ 2e9, at most about 15 s of CPU. n = 20 000 at
  // duplication 1000, which the candidates' memory bound alone allowed, would have run for hours.
  EXPECT_EQ(ihs_max_n(4), 22360);  // floor(sqrt(2e9 / 4)); the 32-bit bound (23 171) is looser
  EXPECT_EQ(ihs_max_n(64), 5590);  // floor(sqrt(2e9 / 64)), as the 32-bit bound (5 793) is looser
  EXPECT_EQ(ihs_max_duplication(4, 10000), 5);  // the default duplication up to n = 10 000 in the study's box
  EXPECT_EQ(ihs_max_duplication(4, 10001), 4);
  EXPECT_GE(ihs_max_duplication(4, 300), 1000);  // the paper's n: any duplication the config allows
  EXPECT_EQ(key_of(4, 22361, 1), "n");
  EXPECT_EQ(key_of(5, 20000, 1000), "duplication");
  EXPECT_EQ(key_of(4, 10001, 5), "duplication");
}

}  // namespace
}  // namespace seareq::sampling
