#include "level_grid.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace seareq::sampling::detail {

namespace {
constexpr int kMaxGridDims = 4;  // more gridded dimensions than this cost more in cells than they prune
}  // namespace

LevelGrid::LevelGrid(int dims, int n, int capacity, double cell_width, double reach)
    : dims_(dims), grid_dims_(std::min(dims, kMaxGridDims)) {
  width_ = std::clamp(static_cast<int>(std::ceil(cell_width)), 1, std::max(n, 1));
  // About one cell per point at most: a wider cell when the hint would make the grid much larger than that.
  const auto cell_count = [&] {
    cells_per_dim_ = (n + width_ - 1) / width_;
    double cells = 1.0;
    for (int d = 0; d < grid_dims_; ++d) cells *= cells_per_dim_;
    return cells;
  };
  while (cell_count() > 4.0 * capacity + 16.0 && width_ < n) width_ = std::min(n, 2 * width_);
  stride_.assign(static_cast<std::size_t>(grid_dims_), 1);
  n_cells_ = 1;
  for (int d = 0; d < grid_dims_; ++d) {
    stride_[static_cast<std::size_t>(d)] = n_cells_;
    n_cells_ *= cells_per_dim_;
  }
  head_.assign(static_cast<std::size_t>(n_cells_), -1);
  next_.assign(static_cast<std::size_t>(capacity), -1);
  coords_.assign(static_cast<std::size_t>(capacity) * dims, 0);
  const double reach_levels = std::floor(std::max(reach, 0.0));
  reach_sq_ = static_cast<std::int64_t>(reach_levels * reach_levels);
  near_.resize(static_cast<std::size_t>(n_cells_));
  // A table instead of a division per dimension and query.
  cell_of_level_.resize(static_cast<std::size_t>(n) + 1);
  for (int level = 1; level <= n; ++level) cell_of_level_[static_cast<std::size_t>(level)] = (level - 1) / width_;
}

void LevelGrid::insert(const std::int32_t* point) {
  const std::int64_t cell = cell_of(point);
  std::copy(point, point + dims_, &coords_[static_cast<std::size_t>(size_) * dims_]);
  next_[static_cast<std::size_t>(size_)] = head_[static_cast<std::size_t>(cell)];
  head_[static_cast<std::size_t>(cell)] = size_;
  ++size_;
  add_to_near_lists(0, 0, 0, point);
}

// Every cell at squared box distance ≤ reach_sq_ from the point, dimension by dimension (cell[] collects the
// cell's coordinates for the list order).
void LevelGrid::add_to_near_lists(int d, std::int64_t index, std::int64_t partial_sq, const std::int32_t* point) {
  if (d == grid_dims_) {
    insert_near(near_[static_cast<std::size_t>(index)], index, point);
    return;
  }
  const std::int64_t u = point[d] - 1;
  const auto own = static_cast<int>(u / width_);
  const std::int64_t stride = stride_[static_cast<std::size_t>(d)];
  add_to_near_lists(d + 1, index + own * stride, partial_sq, point);
  for (int below = own - 1; below >= 0; --below) {
    const std::int64_t gap = u - (static_cast<std::int64_t>(below) + 1) * width_ + 1;
    if (partial_sq + gap * gap > reach_sq_) break;
    add_to_near_lists(d + 1, index + below * stride, partial_sq + gap * gap, point);
  }
  for (int above = own + 1; above < cells_per_dim_; ++above) {
    const std::int64_t gap = static_cast<std::int64_t>(above) * width_ - u;
    if (partial_sq + gap * gap > reach_sq_) break;
    add_to_near_lists(d + 1, index + above * stride, partial_sq + gap * gap, point);
  }
}

// Lists are kept in order of distance from the cell's centre, nearest first: a query then meets a point closer
// than its lower bound, if there is one, within the first few entries (the order changes no answer).
void LevelGrid::insert_near(std::vector<std::uint16_t>& list, std::int64_t index, const std::int32_t* point) const {
  // Twice the centre, per gridded dimension, so that the key stays an integer.
  std::array<std::int64_t, kMaxGridDims> centre2{};
  for (int d = 0; d < grid_dims_; ++d) {
    const std::int64_t j = index / stride_[static_cast<std::size_t>(d)] % cells_per_dim_;
    centre2[static_cast<std::size_t>(d)] = 2 * j * width_ + width_ - 1;
  }
  const auto key = [&](auto coordinate_of) {
    std::int64_t sum = 0;
    for (int d = 0; d < grid_dims_; ++d) {
      const std::int64_t delta = 2 * (static_cast<std::int64_t>(coordinate_of(d)) - 1) - centre2[static_cast<std::size_t>(d)];
      sum += delta * delta;
    }
    return sum;
  };
  const std::int64_t new_key = key([&](int d) { return point[d]; });
  const auto dims = static_cast<std::size_t>(dims_);
  std::size_t lo = 0, hi = list.size() / dims;  // the first entry whose key exceeds new_key
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (key([&](int d) { return list[mid * dims + static_cast<std::size_t>(d)]; }) <= new_key) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  const auto at = list.insert(list.begin() + static_cast<std::ptrdiff_t>(lo * dims), dims, 0);
  for (int d = 0; d < dims_; ++d) at[d] = static_cast<std::uint16_t>(point[d]);
}

// One branch-and-bound query: cells are visited outward from q's own cell, dimension by dimension, skipping
// every cell whose box distance is not below `best` (the smallest squared distance seen, or hi + 1).
struct LevelGrid::Query {
  const LevelGrid& grid;
  const std::int32_t* q;
  std::int64_t lo;
  std::int64_t best;
  std::array<int, kMaxGridDims> cell{};

  // True once a point closer than lo is seen: the answer is then kOutside whatever else is stored.
  bool scan_cell(std::int64_t index) {
    for (std::int32_t i = grid.head_[static_cast<std::size_t>(index)]; i >= 0;
         i = grid.next_[static_cast<std::size_t>(i)]) {
      const std::int32_t* p = &grid.coords_[static_cast<std::size_t>(i) * grid.dims_];
      std::int32_t sum_sq = 0;
      for (int d = 0; d < grid.dims_; ++d) {
        const std::int32_t delta = q[d] - p[d];
        sum_sq += delta * delta;
      }
      if (sum_sq < lo) return true;
      best = std::min<std::int64_t>(best, sum_sq);
    }
    return false;
  }

  bool visit(int d, std::int64_t index, std::int64_t partial_sq) {
    if (d == grid.grid_dims_) return scan_cell(index);
    const std::int64_t stride = grid.stride_[static_cast<std::size_t>(d)];
    const int own = cell[static_cast<std::size_t>(d)];
    const std::int64_t u = q[d] - 1;  // 0-based level; cell j holds u ∈ [j·width, (j + 1)·width − 1]
    if (visit(d + 1, index + own * stride, partial_sq)) return true;
    // Both directions at once, nearest first; each side's box distance only grows, and best only shrinks.
    for (int step = 1;; ++step) {
      bool open = false;
      if (const int below = own - step; below >= 0) {
        const std::int64_t gap = u - (static_cast<std::int64_t>(below) + 1) * grid.width_ + 1;
        if (const std::int64_t sq = partial_sq + gap * gap; sq < best) {
          open = true;
          if (visit(d + 1, index + below * stride, sq)) return true;
        }
      }
      if (const int above = own + step; above < grid.cells_per_dim_) {
        const std::int64_t gap = static_cast<std::int64_t>(above) * grid.width_ - u;
        if (const std::int64_t sq = partial_sq + gap * gap; sq < best) {
          open = true;
          if (visit(d + 1, index + above * stride, sq)) return true;
        }
      }
      if (!open) return false;
    }
  }
};

std::int64_t LevelGrid::scan_all(const std::int32_t* q, std::int64_t lo, std::int64_t bound) const {
  std::int64_t best = bound;
  for (int i = 0; i < size_; ++i) {
    const std::int32_t* p = &coords_[static_cast<std::size_t>(i) * dims_];
    std::int32_t sum_sq = 0;
    for (int d = 0; d < dims_; ++d) {
      const std::int32_t delta = q[d] - p[d];
      sum_sq += delta * delta;
    }
    if (sum_sq < lo) return kOutside;
    best = std::min<std::int64_t>(best, sum_sq);
  }
  return best;
}

std::int64_t LevelGrid::scan_near(const std::int32_t* q, std::int64_t cell, std::int64_t lo, std::int64_t bound) const {
  const std::vector<std::uint16_t>& list = near_[static_cast<std::size_t>(cell)];
  std::int64_t best = bound;
  for (std::size_t i = 0; i < list.size(); i += static_cast<std::size_t>(dims_)) {
    std::int32_t sum_sq = 0;
    for (int d = 0; d < dims_; ++d) {
      const std::int32_t delta = q[d] - static_cast<std::int32_t>(list[i + static_cast<std::size_t>(d)]);
      sum_sq += delta * delta;
    }
    if (sum_sq < lo) return kOutside;
    best = std::min<std::int64_t>(best, sum_sq);
  }
  return best;
}

std::int64_t LevelGrid::nearest_sq_within(const std::int32_t* q, std::int64_t cell, std::int64_t lo,
                                          std::int64_t hi) const {
  if (size_ == 0 || lo > hi) return kOutside;
  // Within the reach, q's own list holds every point that can matter: a point within √hi of q is within √hi of
  // q's cell.
  if (hi <= reach_sq_) {
    const std::int64_t best = scan_near(q, cell, lo, hi + 1);
    return best <= hi ? best : kOutside;
  }
  // A ball that meets more cells than there are points is cheaper to answer by scanning the points.
  const double reach = std::sqrt(static_cast<double>(hi)) / width_;  // ball radius in cells
  double cells = 1.0;
  for (int d = 0; d < grid_dims_; ++d) cells *= std::min(static_cast<double>(cells_per_dim_), 2.0 * reach + 1.0);
  std::int64_t best = hi + 1;
  if (cells > size_) {
    best = scan_all(q, lo, best);
  } else {
    Query query{*this, q, lo, best};
    for (int d = 0; d < grid_dims_; ++d) query.cell[static_cast<std::size_t>(d)] = (q[d] - 1) / width_;
    if (query.visit(0, 0, 0)) return kOutside;
    best = query.best;
  }
  return best <= hi ? best : kOutside;
}

}  // namespace seareq::sampling::detail
