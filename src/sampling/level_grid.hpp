#pragma once
// Exact nearest-point queries among integer points that arrive one at a time (internal to the layer; IHS uses
// it for "the distance from a candidate to the nearest chosen point").
//
// A uniform grid of square cells over the first min(dims, 4) dimensions. Each cell keeps the list of the stored
// points within a fixed reach of it (box distance at most `reach`), so that a query whose radius of interest is
// within the reach is one scan of its own cell's list; a wider query walks the cells outward from its own (each
// cell also links the points inside it), opening only cells whose box distance is still below what matters.
// Coordinates are integers, so every distance is exact and the answers are the same as a brute-force scan's,
// bit for bit; only the work differs. A query stops as soon as its answer cannot matter (see nearest_sq_within).

#include <cstdint>
#include <vector>

namespace seareq::sampling::detail {

class LevelGrid {
 public:
  // Answer of nearest_sq_within when the nearest squared distance lies outside [lo, hi].
  static constexpr std::int64_t kOutside = -1;

  // Room for `capacity` points of `dims` integer coordinates in [1, n] (n ≤ 65 535); cells about `cell_width` levels wide
  // (IHS passes d_opt: then the grid has about n cells), and lists of the points within `reach` levels of each
  // cell (memory ≈ capacity · dims · the number of cells within the reach of a point, ≈ 85 for IHS's 1.25 d_opt
  // in 4 dimensions). The caller guarantees dims·(n − 1)² < 2³¹, so squared distances are summed in 32 bits.
  LevelGrid(int dims, int n, int capacity, double cell_width, double reach);

  // Adds a point (dims coordinates). At most `capacity` points.
  void insert(const std::int32_t* point);

  int size() const { return size_; }

  // The cell of a point: what the queries below take, computed once per query point.
  std::int64_t cell_of(const std::int32_t* point) const {
    std::int64_t cell = 0;
    for (int d = 0; d < grid_dims_; ++d) {
      cell += cell_of_level_[static_cast<std::size_t>(point[d])] * stride_[static_cast<std::size_t>(d)];
    }
    return cell;
  }

  // Hints for a query in `cell` a little later (no effect on any answer): the first touches the bookkeeping of
  // the cell's list, the second (issued after the first has had time to arrive) the list's first entries.
  // Queries go to scattered cells, so without them each one waits on memory twice.
  void prefetch_list_header(std::int64_t cell) const { __builtin_prefetch(&near_[static_cast<std::size_t>(cell)]); }
  void prefetch_list(std::int64_t cell) const {
    const std::vector<std::uint16_t>& list = near_[static_cast<std::size_t>(cell)];
    // Only addresses inside the list: an empty list's data() is null, and offsetting null (or past the end)
    // is undefined behaviour even for a hint (UBSan reported it).
    if (list.empty()) return;
    __builtin_prefetch(list.data());
    if (list.size() > 32) __builtin_prefetch(list.data() + 32);
  }

  // The exact minimum over the stored points of the squared Euclidean distance to q, if it lies in [lo, hi]
  // (0 ≤ lo); otherwise kOutside, returned as soon as a point closer than lo is seen or no point within hi is
  // left possible. kOutside also when the grid is empty. `cell` is cell_of(q).
  std::int64_t nearest_sq_within(const std::int32_t* q, std::int64_t cell, std::int64_t lo, std::int64_t hi) const;

 private:
  struct Query;
  std::int64_t scan_all(const std::int32_t* q, std::int64_t lo, std::int64_t bound) const;
  std::int64_t scan_near(const std::int32_t* q, std::int64_t cell, std::int64_t lo, std::int64_t bound) const;
  void add_to_near_lists(int d, std::int64_t index, std::int64_t partial_sq, const std::int32_t* point);
  void insert_near(std::vector<std::uint16_t>& list, std::int64_t index, const std::int32_t* point) const;

  int dims_;
  int grid_dims_;         // the first grid_dims_ dimensions are gridded
  int width_;             // cell width in levels
  int cells_per_dim_;     // ceil(n / width_)
  std::int64_t n_cells_;  // cells_per_dim_^grid_dims_
  std::vector<std::int64_t> stride_;  // cell index = Σ (coordinate − 1) / width_ · stride_[d]
  std::vector<std::int32_t> cell_of_level_;  // (level − 1) / width_, for levels 1 … n
  std::vector<std::int32_t> head_;    // first point of each cell, −1 if none
  std::vector<std::int32_t> next_;    // next point in the same cell, −1 at the end
  std::vector<std::int32_t> coords_;  // point-major, dims_ per point, in insertion order
  std::int64_t reach_sq_;             // the lists hold the points at squared box distance ≤ reach_sq_
  // Per cell, the coordinates of the points within reach, 16 bits each (n ≤ 65 535): the lists are most of the
  // memory, and the narrower they are the more of them stay in cache.
  std::vector<std::vector<std::uint16_t>> near_;
  int size_ = 0;
};

}  // namespace seareq::sampling::detail
