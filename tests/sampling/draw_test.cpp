// draw_samples: the stage's entry point composes the samplers, mappings and metrics as documented.
#include "seareq/sampling/draw.hpp"

#include <gtest/gtest.h>

#include "seareq/core/error.hpp"
#include "seareq/sampling/ihs.hpp"
#include "seareq/sampling/lhs.hpp"
#include "seareq/sampling/sobol.hpp"

namespace seareq::sampling {
namespace {

TEST(DrawSamples, IhsReproducesTheReferenceThroughTheEntryPoint) {
  const SampleSet set = draw_samples({SamplingMethod::ihs, 10, 17, 5, false}, unit_cube(2), /*with_metrics=*/true);
  ASSERT_TRUE(set.metrics.has_value());
  EXPECT_EQ(set.n, 10);
  EXPECT_EQ(set.dims, 2);
  EXPECT_EQ(set.levels, (std::vector<int>{10, 8, 8, 2, 7, 5, 9, 9, 6, 10, 5, 7, 2, 6, 4, 4, 3, 1, 1, 3}));
  EXPECT_EQ(set.seed_out, 1207526547);
  EXPECT_NEAR(set.metrics->mean_min_dist, 2.612355, 1e-6);
  EXPECT_NEAR(set.metrics->std_min_dist, 0.646017, 1e-6);
  EXPECT_DOUBLE_EQ(set.metrics->cov_min_dist, set.metrics->std_min_dist / set.metrics->mean_min_dist);
  EXPECT_DOUBLE_EQ(set.value(0, 0), 0.95);  // level 10 of 10 → centre of the last cell
  EXPECT_DOUBLE_EQ(set.value(0, 1), 0.75);  // level 8 of 10
}

TEST(DrawSamples, DefaultSpecOnTheSlipBoxIsAnIhsOfThreeHundred) {
  const SampleSet set = draw_samples(SamplingSpec{}, slip_box());
  EXPECT_EQ(set.n, 300);
  EXPECT_EQ(set.dims, 4);
  EXPECT_TRUE(is_latin_hypercube(set.levels, 4));
  const ParameterBox box = slip_box();
  for (int i = 0; i < set.n; ++i) {
    for (int d = 0; d < 4; ++d) {
      EXPECT_GT(set.value(i, d), box.ranges[d].lo);
      EXPECT_LT(set.value(i, d), box.ranges[d].hi);
    }
  }
}

TEST(DrawSamples, JitterKeepsTheDesignAndContinuesTheGenerator) {
  const ParameterBox box = slip_box();
  const SampleSet plain = draw_samples({SamplingMethod::lhs, 40, 99, 5, false}, box, true);
  const SampleSet jittered = draw_samples({SamplingMethod::lhs, 40, 99, 5, true}, box, true);
  EXPECT_EQ(plain.levels, jittered.levels);
  EXPECT_EQ(plain.metrics->mean_min_dist, jittered.metrics->mean_min_dist);  // metrics are of the design
  MinimalStandardRng rng(99);
  lhs_levels(4, 40, rng);
  const auto expected = map_levels_jittered(plain.levels, 40, box, rng);
  EXPECT_EQ(jittered.values, expected);
  EXPECT_EQ(jittered.seed_out, rng.seed());
  EXPECT_NE(plain.seed_out, jittered.seed_out);
}

TEST(DrawSamples, RandomHasNoLevelsAndMetricsInLevelUnits) {
  const ParameterBox box{{{"a", 0.0, 2.0, ""}, {"b", -1.0, 0.0, ""}}};
  const SampleSet set = draw_samples({SamplingMethod::random, 50, 7, 5, false}, box, true);
  ASSERT_TRUE(set.metrics.has_value());
  EXPECT_TRUE(set.levels.empty());
  ASSERT_EQ(set.values.size(), 100u);
  MinimalStandardRng rng(7);
  auto unit = uniform_unit_points(2, 50, rng);
  EXPECT_EQ(set.values, map_unit_points(unit, box));
  EXPECT_EQ(set.seed_out, rng.seed());
  for (double& u : unit) u *= 50;
  const SpacingMetrics expected = spacing_metrics(std::span<const double>(unit), 2);
  EXPECT_EQ(set.metrics->mean_min_dist, expected.mean_min_dist);
  EXPECT_EQ(set.metrics->std_min_dist, expected.std_min_dist);
}

TEST(DrawSamples, IhsSpacesBetterThanPlainLhs) {
  // The point of IHS: a smaller spread of nearest-neighbour distances than a random Latin hypercube.
  double ihs_cov = 0.0, lhs_cov = 0.0;
  for (std::int64_t seed = 1; seed <= 5; ++seed) {
    ihs_cov += draw_samples({SamplingMethod::ihs, 60, seed, 5, false}, unit_cube(4), true).metrics->cov_min_dist;
    lhs_cov += draw_samples({SamplingMethod::lhs, 60, seed, 5, false}, unit_cube(4), true).metrics->cov_min_dist;
  }
  EXPECT_LT(ihs_cov, lhs_cov);
}

TEST(DrawSamples, MetricsOnlyWhenAskedAndTheValuesDoNotDependOnIt) {
  for (SamplingMethod method : {SamplingMethod::ihs, SamplingMethod::lhs, SamplingMethod::random, SamplingMethod::sobol}) {
    const SampleSet without = draw_samples({method, 30, 5, 5, true}, slip_box());
    const SampleSet with = draw_samples({method, 30, 5, 5, true}, slip_box(), true);
    EXPECT_FALSE(without.metrics.has_value()) << to_string(method);
    EXPECT_TRUE(with.metrics.has_value()) << to_string(method);
    EXPECT_EQ(without.values, with.values) << to_string(method);
    EXPECT_EQ(without.seed_out, with.seed_out) << to_string(method);
  }
}

TEST(DrawSamples, SobolIsTheScrambledSequenceMappedToTheBoxWithoutLevels) {
  const ParameterBox box = slip_box();
  const SampleSet set = draw_samples({SamplingMethod::sobol, 64, 23, 5, /*jitter ignored*/ true}, box, true);
  EXPECT_TRUE(set.levels.empty());
  MinimalStandardRng rng(23);
  std::vector<double> unit = sobol_unit_points(4, 64, rng);
  EXPECT_EQ(set.values, map_unit_points(unit, box));
  EXPECT_EQ(set.seed_out, rng.seed());
  for (double& u : unit) u *= 64;
  EXPECT_EQ(set.metrics->mean_min_dist, spacing_metrics(std::span<const double>(unit), 4).mean_min_dist);
}

TEST(DrawSamples, RejectsBadSpecsNamingTheKey) {
  const auto key_of = [](const SamplingSpec& spec, const ParameterBox& box) {
    try {
      draw_samples(spec, box);
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string("no error");
  };
  const ParameterBox box = slip_box();
  EXPECT_EQ(key_of({SamplingMethod::ihs, 0, 17, 5, false}, box), "n");
  EXPECT_EQ(key_of({SamplingMethod::ihs, 10, 0, 5, false}, box), "seed");
  EXPECT_EQ(key_of({SamplingMethod::ihs, 10, 2147483647, 5, false}, box), "seed");
  EXPECT_EQ(key_of({SamplingMethod::ihs, 10, 17, 0, false}, box), "duplication");
  EXPECT_EQ(key_of({SamplingMethod::lhs, 10, 17, 0, false}, box), "no error");  // duplication is IHS-only
  EXPECT_EQ(key_of({SamplingMethod::random, 10, 17, 5, false}, ParameterBox{}), "dims");
}

TEST(SamplingMethod, ParsesItsNamesAndRejectsOthers) {
  for (SamplingMethod m : {SamplingMethod::ihs, SamplingMethod::lhs, SamplingMethod::random, SamplingMethod::sobol}) {
    EXPECT_EQ(parse_sampling_method(to_string(m)), m);
  }
  try {
    parse_sampling_method("halton");
    ADD_FAILURE() << "halton accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "method");
    EXPECT_NE(std::string(e.what()).find("halton"), std::string::npos);
  }
}

}  // namespace
}  // namespace seareq::sampling
