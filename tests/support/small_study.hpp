#pragma once
// The paper's study made small for end-to-end tests: n samples of the Table 1 box and points × points grids.

#include "seareq/study/config.hpp"

namespace seareq::test {

inline study::StudyConfig small_paper_study(int n, int points = 3) {
  study::StudyConfig config = study::paper_study();
  config.sampling.n = n;
  for (study::RoundSpec& round : config.rounds) round.x.points = round.y.points = points;
  return config;
}

}  // namespace seareq::test
