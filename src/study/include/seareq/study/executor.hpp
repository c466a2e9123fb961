#pragma once
// The one place the study's trials are run: every stage hands its trials to TrialExecutor::run by index, and the
// executor splits them into chunks, runs each chunk's indices across the MPI ranks (index k of a chunk on rank
// k mod size) and on oneTBB's threads inside each rank, then gives every rank every result of the chunk in index
// order (an allgather of packed doubles), and hands the packed chunk to a ChunkStore (the resume journal) or
// takes it from there instead of running it. Results are written by index and never depend on the schedule, so
// ranks, threads and a resume change no byte of any result.

#include <atomic>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace seareq::study {

// A trial's result as doubles: what crosses ranks and lands in the journal. Integers and enums are stored as
// doubles (exact below 2^53); doubles bit for bit.
class Packer {
 public:
  void put(double v) { data_.push_back(v); }
  void put_int(long v) { data_.push_back(static_cast<double>(v)); }
  void put_vector(const std::vector<double>& v) {
    put_int(static_cast<long>(v.size()));
    data_.insert(data_.end(), v.begin(), v.end());
  }
  void put_ints(const std::vector<int>& v) {
    put_int(static_cast<long>(v.size()));
    for (int x : v) put_int(x);
  }
  std::vector<double>& data() { return data_; }

 private:
  std::vector<double> data_;
};

// Reads what a Packer wrote, in the same order. A short or malformed record throws std::runtime_error (a
// journal that does not match the code that reads it).
class Unpacker {
 public:
  Unpacker(const double* begin, const double* end) : at_(begin), end_(end) {}
  double get() {
    if (at_ == end_) throw std::runtime_error("packed trial result ends early");
    return *at_++;
  }
  long get_int() { return static_cast<long>(get()); }
  int get_int32() { return static_cast<int>(get()); }
  std::vector<double> get_vector() {
    const std::size_t n = count();
    std::vector<double> v(at_, at_ + n);
    at_ += n;
    return v;
  }
  std::vector<int> get_ints() {
    const std::size_t n = count();
    std::vector<int> v(n);
    for (int& x : v) x = get_int32();
    return v;
  }
  bool done() const { return at_ == end_; }
  const double* position() const { return at_; }

 private:
  std::size_t count() {
    const long n = get_int();
    if (n < 0 || n > end_ - at_) throw std::runtime_error("packed trial result has a bad length");
    return static_cast<std::size_t>(n);
  }
  const double* at_;
  const double* end_;
};

// Where finished chunks are kept (the resume journal of `seareq run`, io/journal.hpp). A chunk is one stage's
// indices [begin, end), packed in index order, each index's record preceded by its length. Only rank 0 calls it.
class ChunkStore {
 public:
  virtual ~ChunkStore() = default;
  virtual std::optional<std::vector<double>> find(const std::string& stage, long begin, long end) = 0;
  // Durable when it returns: a kill at any moment leaves the chunk either stored whole or absent.
  virtual void put(const std::string& stage, long begin, long end, const std::vector<double>& data) = 0;
};

// Runs a stage's indexed trials (see the header comment). One per run_study, shared by its stages.
class TrialExecutor {
 public:
  struct Options {
    const std::atomic<bool>* cancel = nullptr;
    std::function<void(const std::string&, long, long)> progress;  // (stage, done, total), rank 0 only
    ChunkStore* store = nullptr;                                     // rank 0's journal, or none
  };
  explicit TrialExecutor(Options options) : options_(std::move(options)) {}

  // Runs run(k) for k in [0, n) (run writes k's result into the caller's arrays, by index); with ranks or a
  // store, pack(k, p) writes k's result and unpack(k, u) reads it back into the arrays on every rank. chunk:
  // indices per chunk (the unit of progress, of the journal and of cancellation; fixed per stage, so a resume
  // finds the chunks whatever the ranks and threads). Throws Cancelled when the cancel flag is raised on any
  // rank (at a chunk's end, so the journal holds whole chunks only).
  void run(const std::string& stage, long n, long chunk, const std::function<void(long)>& run,
           const std::function<void(long, Packer&)>& pack, const std::function<void(long, Unpacker&)>& unpack) const;

  // Chunks taken from the store (a resume's reuse), by this executor and every one without_progress made of it.
  long reused_chunks() const { return *reused_; }

  // The same executor without its progress callback, for stages whose caller reports progress in its own
  // units (report): a frontier's points, counted by line. Its reused chunks count as this one's, so that the
  // stage's timing knows that some of them were read, not run.
  TrialExecutor without_progress() const {
    Options quiet = options_;
    quiet.progress = nullptr;
    TrialExecutor same(std::move(quiet));
    same.reused_ = reused_;
    return same;
  }
  // The progress callback (rank 0 only), for such a stage.
  void report(const std::string& stage, long done, long total) const;

 private:
  bool cancelled() const;
  Options options_;
  std::shared_ptr<long> reused_ = std::make_shared<long>(0);  // shared with without_progress's copies
};

inline constexpr long kTrialChunk = 1024;   // SEA trials per chunk
inline constexpr long kSampleChunk = 256;   // samples per chunk of stages 2 and 3 (~24 kB packed each)

}  // namespace seareq::study
