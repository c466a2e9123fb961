#pragma once
// Stage 5 (docs/method.md §6): from a round's grid of pooled RMSE to a requirement on its two parameters.
//
// A corner (p*, q*) of the grid is admissible when the largest RMSE over every grid point at least as
// demanding in both parameters meets the threshold: an actuator at least that good in both is good enough.
// The Pareto set holds the admissible corners that no other admissible corner beats in both demands; the
// chosen corner is the least demanding one (smallest sum of demands normalised to [0, 1] along each axis;
// ties go to the smaller demand on the first axis).

#include <optional>
#include <vector>

#include "seareq/study/config.hpp"

namespace seareq::study {

struct Corner {
  int i = 0, j = 0;          // grid indices along x and y
  double x = 0.0, y = 0.0;   // parameter values (config units)
  double worst_rmse_m = 0.0; // max RMSE over the grid points at least as demanding
  double demand = 0.0;       // normalised demand sum, in [0, 2]
};

struct RequirementResult {
  double threshold_m = 0.0;         // the criterion as an RMSE bound
  double reference_rmse_m = 0.0;    // relative criterion: RMSE at the least demanding corner; else 0
  std::vector<Corner> pareto;       // admissible and not dominated, in grid order (x-major)
  std::optional<Corner> chosen;     // empty when no corner is admissible (a finding, not an error)
};

// rmse is x-major (index i·ny + j) over xs × ys; dx, dy say which way each parameter is more demanding.
RequirementResult find_requirement(const std::vector<double>& xs, const std::vector<double>& ys,
                                   const std::vector<double>& rmse, Demanding dx, Demanding dy, double threshold_m);

// The threshold of a relative criterion: (1 − reduction)·RMSE at the grid's least demanding corner.
double least_demanding_rmse(const std::vector<double>& xs, const std::vector<double>& ys,
                            const std::vector<double>& rmse, Demanding dx, Demanding dy);

}  // namespace seareq::study
