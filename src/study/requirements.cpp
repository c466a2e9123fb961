#include "seareq/study/requirements.hpp"

#include <algorithm>
#include <cmath>

namespace seareq::study {
namespace {

// Demand rank of grid index k along an axis of n points: 0 for the least demanding end.
int rank(int k, int n, Demanding d) { return d == Demanding::higher ? k : n - 1 - k; }
int index_of_rank(int r, int n, Demanding d) { return d == Demanding::higher ? r : n - 1 - r; }

}  // namespace

double least_demanding_rmse(const std::vector<double>& xs, const std::vector<double>& ys,
                            const std::vector<double>& rmse, Demanding dx, Demanding dy) {
  const int nx = static_cast<int>(xs.size()), ny = static_cast<int>(ys.size());
  return rmse[index_of_rank(0, nx, dx) * ny + index_of_rank(0, ny, dy)];
}

RequirementResult find_requirement(const std::vector<double>& xs, const std::vector<double>& ys,
                                   const std::vector<double>& rmse, Demanding dx, Demanding dy, double threshold_m) {
  RequirementResult result;
  result.threshold_m = threshold_m;
  const int nx = static_cast<int>(xs.size()), ny = static_cast<int>(ys.size());
  // worst[rx][ry]: max RMSE over ranks ≥ (rx, ry), filled from the most demanding corner backwards.
  std::vector<double> worst(static_cast<std::size_t>(nx) * ny, 0.0);
  auto at = [&](int rx, int ry) -> double& { return worst[static_cast<std::size_t>(rx) * ny + ry]; };
  for (int rx = nx - 1; rx >= 0; --rx) {
    for (int ry = ny - 1; ry >= 0; --ry) {
      double w = rmse[index_of_rank(rx, nx, dx) * ny + index_of_rank(ry, ny, dy)];
      if (std::isnan(w)) w = INFINITY;  // an unknown point can never vouch for a corner
      if (rx + 1 < nx) w = std::max(w, at(rx + 1, ry));
      if (ry + 1 < ny) w = std::max(w, at(rx, ry + 1));
      at(rx, ry) = w;
    }
  }
  auto admissible = [&](int rx, int ry) { return at(rx, ry) <= threshold_m; };
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const int rx = rank(i, nx, dx), ry = rank(j, ny, dy);
      if (!admissible(rx, ry)) continue;
      // Dominated if a less demanding neighbour along either axis is admissible too (admissibility is
      // monotone: every corner more demanding than an admissible one is admissible).
      if ((rx > 0 && admissible(rx - 1, ry)) || (ry > 0 && admissible(rx, ry - 1))) continue;
      const double demand = (nx > 1 ? static_cast<double>(rx) / (nx - 1) : 0.0) +
                            (ny > 1 ? static_cast<double>(ry) / (ny - 1) : 0.0);
      result.pareto.push_back({i, j, xs[i], ys[j], at(rx, ry), demand});
    }
  }
  for (const Corner& c : result.pareto) {
    const auto rx = [&](const Corner& k) { return rank(k.i, nx, dx); };
    if (!result.chosen || c.demand < result.chosen->demand - 1e-12 ||
        (std::fabs(c.demand - result.chosen->demand) <= 1e-12 && rx(c) < rx(*result.chosen))) {
      result.chosen = c;
    }
  }
  return result;
}

}  // namespace seareq::study
