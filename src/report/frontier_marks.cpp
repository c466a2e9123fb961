#include "frontier_marks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace seareq::report {
namespace {

bool refined_status(const std::string& s) { return s == "crossed" || s == "crossed_more_than_once"; }

bool same_value(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max({1.0, std::fabs(a), std::fabs(b)}); }

// Index a of the grid interval [v[a], v[a + 1]] holding c (clamped to the grid's intervals).
std::size_t interval_of(const std::vector<double>& v, double c) {
  const auto it = std::upper_bound(v.begin(), v.end(), c);
  const std::size_t a = it == v.begin() ? 0 : static_cast<std::size_t>(it - v.begin()) - 1;
  return std::min(a, v.size() >= 2 ? v.size() - 2 : 0);
}

// Index of the grid value equal to c.
std::size_t index_of(const std::vector<double>& v, double c) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < v.size(); ++k)
    if (std::fabs(v[k] - c) < std::fabs(v[best] - c)) best = k;
  return best;
}

}  // namespace

std::vector<FrontierVertex> frontier_vertices(const RoundTable& round) {
  std::vector<FrontierVertex> out;
  if (!round.frontier) return out;
  const CsvTable& f = *round.frontier;
  const std::size_t c_param = f.column("param"), c_fixed = f.column("fixed_value"), c_cross = f.column("crossing");
  const std::size_t c_status = f.column("status");
  for (std::size_t r = 0; r < f.rows.size(); ++r) {
    if (!refined_status(f.field(r, c_status)) || f.field(r, c_cross).empty()) continue;
    const bool along_x = f.field(r, c_param) == round.x_key;
    const double crossing = f.number(r, c_cross), fixed = f.number(r, c_fixed);
    out.push_back(along_x ? FrontierVertex{crossing, fixed, true} : FrontierVertex{fixed, crossing, false});
  }
  return out;
}

std::vector<std::vector<std::size_t>> frontier_chains(const std::vector<FrontierVertex>& vertices,
                                                      const std::vector<double>& xs, const std::vector<double>& ys) {
  const std::size_t n = vertices.size();
  std::vector<std::vector<std::size_t>> chains;
  if (n == 0) return chains;
  const double sx = xs.size() > 1 ? xs.back() - xs.front() : 1.0, sy = ys.size() > 1 ? ys.back() - ys.front() : 1.0;
  const auto distance = [&](std::size_t a, std::size_t b) {
    return std::hypot((vertices[a].x - vertices[b].x) / sx, (vertices[a].y - vertices[b].y) / sy);
  };
  // The cells (lower-left grid indices) on whose sides each crossing lies.
  std::map<std::array<std::size_t, 2>, std::vector<std::size_t>> cells;
  const std::size_t cells_x = xs.size() >= 2 ? xs.size() - 1 : 0, cells_y = ys.size() >= 2 ? ys.size() - 1 : 0;
  for (std::size_t k = 0; k < n; ++k) {
    const FrontierVertex& v = vertices[k];
    const std::size_t a = v.along_x ? interval_of(xs, v.x) : interval_of(ys, v.y);  // along the line
    const std::size_t j = v.along_x ? index_of(ys, v.y) : index_of(xs, v.x);        // the line's grid index
    for (std::size_t side : {j, j - 1}) {  // the cells above and below (left and right of) the line
      if (side == static_cast<std::size_t>(-1) || side >= (v.along_x ? cells_y : cells_x) ||
          a >= (v.along_x ? cells_x : cells_y))
        continue;
      cells[v.along_x ? std::array{a, side} : std::array{side, a}].push_back(k);
    }
  }
  std::vector<std::vector<std::size_t>> next(n);
  const auto join = [&](std::size_t a, std::size_t b) {
    next[a].push_back(b);
    next[b].push_back(a);
  };
  for (const auto& entry : cells) {
    const auto& in = entry.second;  // a named reference, not a structured binding: clang 14 cannot capture one
    if (in.size() == 2) {
      join(in[0], in[1]);
    } else if (in.size() == 4) {  // a saddle: the pairing of least total length
      const std::array<std::array<std::size_t, 4>, 3> pairings{{{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}}};
      const auto length = [&](const std::array<std::size_t, 4>& p) {
        return distance(in[p[0]], in[p[1]]) + distance(in[p[2]], in[p[3]]);
      };
      const auto best = *std::min_element(pairings.begin(), pairings.end(),
                                          [&](const auto& a, const auto& b) { return length(a) < length(b); });
      join(in[best[0]], in[best[1]]);
      join(in[best[2]], in[best[3]]);
    } else if (in.size() == 3) {  // a line crossed more than once reports one crossing: join the nearest two
      std::array<std::size_t, 2> pair{in[0], in[1]};
      for (std::size_t a = 0; a < 3; ++a)
        for (std::size_t b = a + 1; b < 3; ++b)
          if (distance(in[a], in[b]) < distance(pair[0], pair[1])) pair = {in[a], in[b]};
      join(pair[0], pair[1]);
    }
  }
  // Walk open chains from their ends first, then what is left (closed loops).
  std::vector<bool> seen(n, false);
  const auto walk = [&](std::size_t start) {
    std::vector<std::size_t> chain{start};
    seen[start] = true;
    for (std::size_t cur = start;;) {
      const auto it = std::find_if(next[cur].begin(), next[cur].end(), [&](std::size_t m) { return !seen[m]; });
      if (it == next[cur].end()) break;
      cur = *it;
      seen[cur] = true;
      chain.push_back(cur);
    }
    if (chain.size() > 2 && std::find(next[chain.back()].begin(), next[chain.back()].end(), start) != next[chain.back()].end())
      chain.push_back(start);  // a loop
    chains.push_back(chain);
  };
  for (std::size_t k = 0; k < n; ++k)
    if (!seen[k] && next[k].size() < 2) walk(k);
  for (std::size_t k = 0; k < n; ++k)
    if (!seen[k]) walk(k);
  return chains;
}

RequirementMark requirement_mark(const RoundTable& round) {
  const nlohmann::json& info = round.info;
  RequirementMark m;
  if (!info.contains("requirement_point") || info.at("requirement_point").is_null()) return m;
  const nlohmann::json& p = info.at("requirement_point");
  m.present = true;
  m.x = p.at("values").at(round.x_key).get<double>();
  m.y = p.at("values").at(round.y_key).get<double>();
  const nlohmann::json& line = p.at("line");
  m.along_x = line.at("param").get<std::string>() == round.x_key;
  m.refined = refined_status(line.at("status").get<std::string>());
  if (!m.refined || !round.frontier) return m;
  const CsvTable& f = *round.frontier;
  const double fixed = line.at("fixed_value").get<double>();
  for (std::size_t r = 0; r < f.rows.size(); ++r) {
    if (f.field(r, f.column("param")) != line.at("param").get<std::string>() ||
        !same_value(f.number(r, f.column("fixed_value")), fixed) || f.field(r, f.column("ci95_lo")).empty())
      continue;
    m.has_ci95 = true;
    m.ci95_lo = f.number(r, f.column("ci95_lo"));
    m.ci95_hi = f.number(r, f.column("ci95_hi"));
    break;
  }
  return m;
}

}  // namespace seareq::report
