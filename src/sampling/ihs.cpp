#include "seareq/sampling/ihs.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "level_grid.hpp"
#include "validate.hpp"

namespace seareq::sampling {

namespace {

// Work per task: a step's candidates go to threads in blocks of this many (fewer blocks mean fewer queries that
// start without a bound from the others), its draws by dimension once there are this many coordinates.
constexpr int kCandidatesPerBlock = 1024;
constexpr std::int64_t kParallelDrawCoordinates = 8192;

// In place, states[j] (j < size) becomes MinimalStandardRng::int_of_state(states[j], 0, count − 1 − j): the pool
// position of the j-th draw of a pass without replacement from the end of a pool of `count` entries. The same
// arithmetic, but with 32-bit truncation (|x| ≤ count < 2³¹), so that the loop vectorises.
void positions_of_states(std::int32_t* states, int size, int count) {
  for (int j = 0; j < size; ++j) {
    const double r = static_cast<double>(states[j]) * kUnitScale;
    const double b = static_cast<double>(count - 1 - j);
    const double x = (1.0 - r) * (0.0 - 0.5) + r * (b + 0.5);
    const auto whole = static_cast<std::int32_t>(x);
    const double fraction = x - static_cast<double>(whole);
    const std::int32_t value = whole + (fraction >= 0.5 ? 1 : 0) - (fraction <= -0.5 ? 1 : 0);
    const std::int32_t last = count - 1 - j;
    states[j] = value < 0 ? 0 : (value > last ? last : value);
  }
}

// The reference's score of a candidate whose nearest chosen point is at squared distance sum_sq. Levels are
// integers, so sum_sq is exact, and sqrt is correctly rounded: this is bit for bit the reference's gap.
double gap_of(std::int64_t sum_sq, double d_opt) { return std::abs(std::sqrt(static_cast<double>(sum_sq)) - d_opt); }

// The squared distances s ∈ [lo, hi] whose gap is below best_gap: the only ones with which a later candidate can
// displace the best (strict <, so ties keep the lowest index, as the reference does). They form one interval of
// integers because the computed gap is non-increasing in s while √s ≤ d_opt and non-decreasing after (sqrt,
// the subtraction and abs are monotone in floating point). Empty (lo > hi) when no s can beat best_gap.
struct BeatingWindow {
  std::int64_t lo = 0;
  std::int64_t hi = 0;
};

BeatingWindow beating_window(double best_gap, double d_opt, std::int64_t s_max) {
  if (!(best_gap < std::numeric_limits<double>::infinity())) return {0, s_max};
  // The smallest gap is at ⌊d_opt²⌋ or ⌈d_opt²⌉: consecutive squares' roots differ by ≈ 1/(2 d_opt), far more
  // than the rounding of d_opt², so a neighbourhood of ±2 around the rounded square holds it.
  const std::int64_t centre = std::clamp<std::int64_t>(std::llround(d_opt * d_opt), 0, s_max);
  std::int64_t s_min = centre;
  for (std::int64_t s = std::max<std::int64_t>(0, centre - 2); s <= std::min(s_max, centre + 2); ++s) {
    if (gap_of(s, d_opt) < gap_of(s_min, d_opt)) s_min = s;
  }
  if (!(gap_of(s_min, d_opt) < best_gap)) return {1, 0};
  // Binary searches for the two ends; the predicate is monotone on each side of s_min.
  std::int64_t below = -1, inside = s_min;  // gap(below) ≥ best_gap (or −1), gap(inside) < best_gap
  while (inside - below > 1) {
    const std::int64_t mid = below + (inside - below) / 2;
    (gap_of(mid, d_opt) < best_gap ? inside : below) = mid;
  }
  const std::int64_t lo = inside;
  std::int64_t last = s_min, above = s_max + 1;  // gap(last) < best_gap, gap(above) ≥ best_gap (or s_max + 1)
  while (above - last > 1) {
    const std::int64_t mid = last + (above - last) / 2;
    (gap_of(mid, d_opt) < best_gap ? last : above) = mid;
  }
  return {lo, last};
}

// Dimension d's candidate coordinates of one step, in `row`: `duplication` copies of the `count` unused levels,
// drawn without replacement from the end by the generator states that follow `start` (the reference's pass: the
// j-th draw takes pool position p = int_of_state(s_j, 0, n − 1 − j) into candidate n − 1 − j and moves the last
// free entry to p, which in place is a swap). The states come in batches small enough to stay in cache.
void draw_dimension(const int* unused, int count, int duplication, std::int32_t start, std::int32_t* row) {
  const int n_candidates = duplication * count;
  for (int copy = 0; copy < duplication; ++copy) std::copy(unused, unused + count, row + static_cast<std::ptrdiff_t>(copy) * count);
  MinimalStandardRng rng(start);
  constexpr int kBatch = 1024;
  std::array<std::int32_t, kBatch> states{};
  for (int first = 0; first < n_candidates; first += kBatch) {
    const int size = std::min(kBatch, n_candidates - first);
    rng.next_states(std::span<std::int32_t>(states.data(), static_cast<std::size_t>(size)));
    positions_of_states(states.data(), size, n_candidates - first);
    for (int j = 0; j < size; ++j) std::swap(row[n_candidates - 1 - (first + j)], row[states[static_cast<std::size_t>(j)]]);
  }
}

// The best candidate of a block, or of a whole step: the smallest gap, then the lowest index.
struct Choice {
  double gap = std::numeric_limits<double>::infinity();
  int index = -1;
};

// The smallest gap found so far by any block of a step. Only ever lowered, so every block may dismiss a candidate
// whose gap is above it (another candidate is strictly better); not one whose gap equals it, since that one might
// have the lower index.
class SharedGap {
 public:
  double get() const { return gap_.load(std::memory_order_relaxed); }
  void lower_to(double gap) {
    double seen = gap_.load(std::memory_order_relaxed);
    while (gap < seen && !gap_.compare_exchange_weak(seen, gap, std::memory_order_relaxed)) {
    }
  }

 private:
  std::atomic<double> gap_{std::numeric_limits<double>::infinity()};
};

// A thread's copy of its block of candidates: point-major (the grid's layout) and each one's grid cell.
struct BlockScratch {
  std::vector<std::int32_t> points;
  std::vector<std::int64_t> cells;
};

// Candidates [begin, end) of a step, in index order, each asking the grid only for a nearest squared distance
// inside the window that could still matter: a gap below the block's best so far (strict, so ties keep the
// lower index) and not above the step's shared best. Most are dismissed by one close chosen point, or by an
// empty ball around them.
Choice choose_in_block(const std::int32_t* rows, std::size_t row_stride, int dims, int begin, int end,
                       const detail::LevelGrid& chosen, double d_opt, std::int64_t s_max, SharedGap& shared,
                       BlockScratch& scratch) {
  const auto size = static_cast<std::size_t>(end - begin);
  std::vector<std::int32_t>& points = scratch.points;
  points.resize(size * dims);
  for (int d = 0; d < dims; ++d) {
    const std::int32_t* row = rows + d * row_stride + begin;
    for (std::size_t i = 0; i < size; ++i) points[i * dims + d] = row[i];
  }
  const auto at = [&](std::size_t i) { return &points[i * dims]; };
  std::vector<std::int64_t>& cells = scratch.cells;
  cells.resize(size);
  for (std::size_t i = 0; i < size; ++i) cells[i] = chosen.cell_of(at(i));
  Choice best;
  double shared_seen = shared.get();
  // gap ≤ shared_seen is gap < nextafter(shared_seen, ∞) (and ∞ stays ∞: no bound yet).
  const auto limit = [&] { return std::min(best.gap, std::nextafter(shared_seen, std::numeric_limits<double>::infinity())); };
  BeatingWindow window = beating_window(limit(), d_opt, s_max);
  constexpr std::size_t kHeaderAhead = 16, kListAhead = 8;  // candidates ahead whose memory is requested
  for (std::size_t i = 0; i < size; ++i) {
    if (const double now = shared.get(); now != shared_seen) {
      shared_seen = now;
      window = beating_window(limit(), d_opt, s_max);
    }
    if (window.lo > window.hi) break;
    if (i + kHeaderAhead < size) chosen.prefetch_list_header(cells[i + kHeaderAhead]);
    if (i + kListAhead < size) chosen.prefetch_list(cells[i + kListAhead]);
    const std::int64_t sum_sq = chosen.nearest_sq_within(at(i), cells[i], window.lo, window.hi);
    if (sum_sq == detail::LevelGrid::kOutside) continue;
    best = {gap_of(sum_sq, d_opt), begin + static_cast<int>(i)};
    shared.lower_to(best.gap);
    shared_seen = shared.get();
    window = beating_window(limit(), d_opt, s_max);
  }
  return best;
}

// The candidate whose distance to the nearest chosen point is closest to d_opt; the lowest index among ties,
// exactly as scoring every candidate in order against every chosen point would (the reference's strict <).
// Blocks of candidates go to threads; each finds its own best exactly (choose_in_block dismisses only candidates
// that another is strictly better than, or as good as at a lower index), and the blocks' answers are reduced in
// block order, so the choice does not depend on the thread count or the schedule, only the work does.
int closest_to_optimal(const std::int32_t* rows, std::size_t row_stride, int n_candidates, int dims,
                       const detail::LevelGrid& chosen, double d_opt, std::int64_t s_max,
                       tbb::enumerable_thread_specific<BlockScratch>& scratch) {
  const int n_blocks = (n_candidates + kCandidatesPerBlock - 1) / kCandidatesPerBlock;
  std::vector<Choice> choices(static_cast<std::size_t>(n_blocks));
  SharedGap shared;
  const auto run_block = [&](int b) {
    const int begin = b * kCandidatesPerBlock;
    choices[static_cast<std::size_t>(b)] = choose_in_block(rows, row_stride, dims, begin,
                                                           std::min(n_candidates, begin + kCandidatesPerBlock), chosen,
                                                           d_opt, s_max, shared, scratch.local());
  };
  if (n_blocks == 1) {
    run_block(0);
  } else {
    tbb::parallel_for(tbb::blocked_range<int>(0, n_blocks, 1),
                      [&](const tbb::blocked_range<int>& blocks) {
                        for (int b = blocks.begin(); b != blocks.end(); ++b) run_block(b);
                      },
                      tbb::simple_partitioner());
  }
  Choice best;
  for (const Choice& c : choices) {
    if (c.index >= 0 && c.gap < best.gap) best = c;
  }
  return std::max(best.index, 0);
}

}  // namespace

int ihs_max_n(int dims) {
  // The largest n with dims·(n−1)² ≤ 2³¹ − 1, and with dims·n² ≤ kIhsMaxWork (duplication 1).
  const double d = std::max(dims, 1);
  const double limit = std::floor(std::sqrt(2147483647.0 / d)) + 1.0;
  const double by_time = std::floor(std::sqrt(kIhsMaxWork / d));
  return static_cast<int>(std::min({limit, by_time, 2147483647.0}));
}

int ihs_max_duplication(int dims, int n) {
  const std::int64_t d = std::max(dims, 1), points = std::max(n, 1);
  const std::int64_t by_memory = kIhsMaxCandidateCoordinates / (d * points);
  const double square = static_cast<double>(points) * static_cast<double>(points);
  const double by_time = std::floor(kIhsMaxWork / (static_cast<double>(d) * square));
  return static_cast<int>(std::min<double>(static_cast<double>(by_memory), by_time));
}

std::vector<int> ihs_levels(int dims, int n, int duplication, MinimalStandardRng& rng,
                            const std::atomic<bool>* stop) {
  detail::require_at_least_one("dims", dims);
  detail::require_at_least_one("n", n);
  detail::require_at_least_one("duplication", duplication);
  if (n > ihs_max_n(dims)) {
    throw InputError("n", std::to_string(n),
                     "an integer in [1, " + std::to_string(ihs_max_n(dims)) + "] for IHS in " + std::to_string(dims) +
                         " dimensions (squared distances are summed in 32 bits, and n^2 * dims <= 2e9 distances computed; lhs "
                         "and sobol have no such bound)");
  }
  if (const std::int64_t max_duplication = ihs_max_duplication(dims, n); duplication > max_duplication) {
    throw InputError("duplication", std::to_string(duplication),
                     "an integer in [1, " + std::to_string(max_duplication) + "] for n = " + std::to_string(n) +
                         " in " + std::to_string(dims) + " dimensions (duplication * n * dims <= " +
                         std::to_string(kIhsMaxCandidateCoordinates) + " candidate coordinates held, duplication * "
                         "n^2 * dims <= 2e9 distances computed; lhs and sobol have no such bound)");
  }
  const auto cell = [dims](int slot, int d) { return static_cast<std::size_t>(slot - 1) * dims + d; };
  const double d_opt = static_cast<double>(n) / std::pow(static_cast<double>(n), 1.0 / dims);

  std::vector<int> x(static_cast<std::size_t>(n) * dims, 0);
  for (int d = 0; d < dims; ++d) x[cell(n, d)] = rng.next_int(1, n);

  // avail[d·n + j]: its first `count` entries are the levels still unused in dimension d.
  std::vector<int> avail(static_cast<std::size_t>(dims) * n);
  for (int d = 0; d < dims; ++d) {
    for (int j = 0; j < n; ++j) avail[static_cast<std::size_t>(d) * n + j] = j + 1;
    avail[static_cast<std::size_t>(d) * n + (x[cell(n, d)] - 1)] = n;
  }

  // The candidates of a step dimension-major (row d holds dimension d's draws), sized for the largest step once,
  // so the loop does not allocate; each thread's block of candidates point-major in its own scratch.
  const std::size_t max_candidates = static_cast<std::size_t>(duplication) * (n > 1 ? n - 1 : 1);
  std::vector<std::int32_t> rows(max_candidates * dims);
  tbb::enumerable_thread_specific<BlockScratch> block_scratch;
  // The chosen points (slot n first), in a grid of cells d_opt wide, each listing the chosen points within
  // 1.1 d_opt: once the best gap is below 0.1 d_opt (after a few candidates of each step) a candidate's query is
  // one scan of its cell's list. (Measured at n = 3000: cells of 0.7–1.4 d_opt cost the same; a reach of 1.25 d_opt
  // 20 % more, for longer lists.)
  detail::LevelGrid chosen(dims, n, n, d_opt, 1.1 * d_opt);
  const std::int64_t s_max = static_cast<std::int64_t>(dims) * (n - 1) * (n - 1);  // the largest squared distance
  chosen.insert(&x[cell(n, 0)]);

  for (int count = n - 1; count >= 2; --count) {
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) return {};
    const int n_candidates = duplication * count;
    // Dimension by dimension, a draw without replacement from the end of the pool (the reference's order): the
    // draws of dimension d are the n_candidates generator steps after those of dimensions 0 … d − 1, so each
    // dimension starts at its own jump of the generator and the dimensions can be drawn at the same time.
    const std::int32_t step_start = rng.seed();
    const auto draw = [&](int d) {
      draw_dimension(&avail[static_cast<std::size_t>(d) * n], count, duplication,
                     minimal_standard_jump(step_start, static_cast<std::int64_t>(d) * n_candidates),
                     &rows[static_cast<std::size_t>(d) * max_candidates]);
    };
    if (static_cast<std::int64_t>(n_candidates) * dims < kParallelDrawCoordinates) {
      for (int d = 0; d < dims; ++d) draw(d);
    } else {
      tbb::parallel_for(0, dims, draw);
    }
    rng.discard(static_cast<std::int64_t>(dims) * n_candidates);

    // Points chosen so far: slots count + 1 … n.
    const int best = closest_to_optimal(rows.data(), max_candidates, n_candidates, dims, chosen, d_opt, s_max, block_scratch);

    for (int d = 0; d < dims; ++d) {
      const int level = rows[static_cast<std::size_t>(d) * max_candidates + best];
      x[cell(count, d)] = level;
      // The chosen level is overwritten by the last unused one, shrinking the prefix by one (entries past the
      // prefix are never read again, so only the prefix is searched).
      int* row = &avail[static_cast<std::size_t>(d) * n];
      const int last_unused = row[count - 1];
      for (int j = 0; j < count; ++j) {
        if (row[j] == level) row[j] = last_unused;
      }
    }
    chosen.insert(&x[cell(count, 0)]);
  }

  for (int d = 0; d < dims; ++d) x[cell(1, d)] = avail[static_cast<std::size_t>(d) * n];
  return x;
}

}  // namespace seareq::sampling
