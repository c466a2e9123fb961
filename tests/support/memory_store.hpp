#pragma once
// A resume journal in memory (study::ChunkStore) for tests: counts its lookups, hits and stores, and can raise a
// flag after its n-th store (a signal arriving mid-run).

#include <atomic>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "seareq/study/executor.hpp"

namespace seareq::test {

class MemoryStore : public study::ChunkStore {
 public:
  std::optional<std::vector<double>> find(const std::string& stage, long begin, long end) override {
    ++finds;
    const auto it = chunks.find({stage, begin, end});
    if (it == chunks.end()) return std::nullopt;
    ++hits;
    return it->second;
  }
  void put(const std::string& stage, long begin, long end, const std::vector<double>& data) override {
    chunks[{stage, begin, end}] = data;
    if (++puts == stop_after && stop != nullptr) stop->store(true);
  }
  std::map<std::tuple<std::string, long, long>, std::vector<double>> chunks;
  long finds = 0, hits = 0, puts = 0, stop_after = -1;
  std::atomic<bool>* stop = nullptr;
};

}  // namespace seareq::test
