#include "seareq/study/executor.hpp"

#include <algorithm>

#include <tbb/parallel_for.h>

#include "seareq/study/pipeline.hpp"
#include "seareq/study/ranks.hpp"

namespace seareq::study {
namespace {

// Records [begin, end) of one rank's share (every size-th index from begin + first), each with its length.
void unpack_share(const double* data, const double* data_end, long first, long stride, long end,
                  const std::function<void(long, Unpacker&)>& unpack) {
  for (long k = first; k < end; k += stride) {
    Unpacker length(data, data_end);
    const long count = length.get_int();
    const double* record = length.position();
    if (count < 0 || count > data_end - record) throw std::runtime_error("packed chunk has a bad record length");
    Unpacker u(record, record + count);
    unpack(k, u);
    if (!u.done()) throw std::runtime_error("packed trial result is longer than its reader");
    data = record + count;
  }
}

void pack_record(long k, Packer& out, const std::function<void(long, Packer&)>& pack) {
  Packer one;
  pack(k, one);
  out.put_int(static_cast<long>(one.data().size()));
  out.data().insert(out.data().end(), one.data().begin(), one.data().end());
}

}  // namespace

bool TrialExecutor::cancelled() const {
  return options_.cancel != nullptr && options_.cancel->load(std::memory_order_relaxed);
}

void TrialExecutor::report(const std::string& stage, long done, long total) const {
  if (ranks::is_root() && options_.progress) options_.progress(stage, done, total);
}

void TrialExecutor::run(const std::string& stage, long n, long chunk, const std::function<void(long)>& run,
                        const std::function<void(long, Packer&)>& pack,
                        const std::function<void(long, Unpacker&)>& unpack) const {
  const int size = ranks::size(), rank = ranks::rank();
  ChunkStore* store = ranks::is_root() ? options_.store : nullptr;
  const bool journal = ranks::any(store != nullptr);  // rank 0 has the store; the others take its answers
  if (ranks::any(cancelled())) throw Cancelled();  // also a stage with nothing to run stops here
  chunk = std::max<long>(1, chunk);
  for (long begin = 0; begin < n; begin += chunk) {
    const long end = std::min(n, begin + chunk);
    if (journal) {
      // A finished chunk of an earlier, killed run: rank 0 reads it, every rank unpacks it.
      std::optional<std::vector<double>> stored = store != nullptr ? store->find(stage, begin, end) : std::nullopt;
      if (size > 1) {
        std::vector<double> shared = stored ? *stored : std::vector<double>{};
        const bool found = ranks::any(stored.has_value());
        ranks::broadcast(shared);
        if (found) stored = std::move(shared);
      }
      if (stored) {
        unpack_share(stored->data(), stored->data() + stored->size(), begin, 1, end, unpack);
        ++*reused_;
        report(stage, end, n);
        continue;
      }
    }
    // This rank's indices of the chunk: begin + rank, begin + rank + size, ...
    const long mine = (end - begin - rank + size - 1) / size;
    tbb::parallel_for(0L, std::max(0L, mine), [&](long i) {
      if (!cancelled()) run(begin + rank + i * size);
    });
    if (ranks::any(cancelled())) throw Cancelled();
    if (size > 1) {
      Packer out;
      for (long k = begin + rank; k < end; k += size) pack_record(k, out, pack);
      std::vector<int> counts;
      const std::vector<double> all = ranks::allgather(out.data(), counts);
      const double* at = all.data();
      for (int r = 0; r < size; ++r) {
        if (r != rank) unpack_share(at, at + counts[r], begin + r, size, end, unpack);
        at += counts[r];
      }
    }
    if (store != nullptr) {
      Packer ordered;  // index order, whatever the ranks: the journal does not depend on how it was run
      for (long k = begin; k < end; ++k) pack_record(k, ordered, pack);
      store->put(stage, begin, end, ordered.data());
    }
    report(stage, end, n);
  }
}

}  // namespace seareq::study
