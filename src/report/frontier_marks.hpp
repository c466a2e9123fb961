#pragma once
// The frontier and the requirement point as drawn on a round's heatmap (docs/method.md §6), from the round's
// frontier file (round-<name>-frontier.csv) and its requirements.json entry. Private to the report layer.

#include <string>
#include <vector>

#include "seareq/report/results_dir.hpp"

namespace seareq::report {

// A refined crossing of one grid line, as a point of the heatmap's plane (x_key, y_key values, config units).
struct FrontierVertex {
  double x = 0.0, y = 0.0;
  bool along_x = true;  // the line varies x (at a grid value of y); else it varies y
};

// Every crossing the frontier file refined (status crossed or crossed_more_than_once), in file order. Edges
// (holds_everywhere: no bound within the range) and lines without a bound are not crossings and are left out.
std::vector<FrontierVertex> frontier_vertices(const RoundTable& round);

// The vertices joined into polylines the way marching squares joins a contour: two crossings are neighbours
// when they lie on the sides of one grid cell (a cell crossed on four sides pairs them by the shorter total
// length, in axis-normalised units). Each chain is a list of indices into `vertices`; a closed loop repeats
// its first index at the end; a crossing with no neighbour is a chain of one. xs, ys: the grid values, ascending.
std::vector<std::vector<std::size_t>> frontier_chains(const std::vector<FrontierVertex>& vertices,
                                                      const std::vector<double>& xs, const std::vector<double>& ys);

// The round's requirement point with the 95 % bootstrap interval of its line's crossing (when refined).
struct RequirementMark {
  bool present = false;          // the round has a requirement point
  double x = 0.0, y = 0.0;       // the point in the heatmap's plane
  bool along_x = true;           // the interval runs along x (the line varies x) or along y
  bool refined = false;          // on a refined crossing (else an edge of the grid: no bound within the range)
  bool has_ci95 = false;
  double ci95_lo = 0.0, ci95_hi = 0.0;
};
RequirementMark requirement_mark(const RoundTable& round);

}  // namespace seareq::report
