#pragma once
// The stage cache of `seareq check` (issue 18, Speed; docs/check.md): what a check computes from the study
// config alone — the sampling design, Shooting K and the ideal leg of every sample (stages 1–3) and the first
// round's threshold trials — is most of its time and the same for every actuator checked against one study. It
// is kept between checks in one SQLite file per (config, build), in the journal's format (journal.hpp: the
// packed chunks of TrialExecutor, which hand back every double bit for bit), so a cached check writes the same
// bytes as an uncached one.
//
// The key is the config's hash with the build's identity: seareq's version and revision, and the size and
// modification time of the binary the code runs from (as ccache identifies a compiler), so a rebuilt binary
// never reads what another build computed. Files live in default_dir(); the most recently used kKeptFiles are kept.
// A cache that cannot be opened, read or written is switched off with a warning: a check never fails for it.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "seareq/io/journal.hpp"
#include "seareq/study/config.hpp"
#include "seareq/study/executor.hpp"

namespace seareq::io {

class StageCache final : public study::ChunkStore {
 public:
  static constexpr int kKeptFiles = 8;

  // SEAREQ_CACHE_DIR, else $XDG_CACHE_HOME/seareq, else $HOME/.cache/seareq; empty when none of them is set.
  static std::filesystem::path default_dir();

  // Opens dir/check-<hash of key>.sqlite, created (with dir) when absent, emptied when it was written for another
  // key, started afresh (with a warning) when it is not an SQLite database or SQLite finds it damaged (garbage,
  // cut short); never removes a file other checks may have open
  // (checks started together share it); removes all but the kKeptFiles most recently used. Never throws for the
  // file system: a failure leaves the cache off (usable() false, warning() says why).
  StageCache(const std::filesystem::path& dir, const std::string& key);
  ~StageCache() override;
  StageCache(const StageCache&) = delete;
  StageCache& operator=(const StageCache&) = delete;

  std::optional<std::vector<double>> find(const std::string& stage, long begin, long end) override;
  void put(const std::string& stage, long begin, long end, const std::vector<double>& data) override;

  bool usable() const { return journal_.has_value(); }
  // "" unless the cache was switched off (usable() false) or its damaged file was started afresh (usable() true)
  const std::string& warning() const { return warning_; }
  long found() const { return found_; }    // chunks taken from the cache
  long stored() const { return stored_; }  // chunks written to it
  const std::filesystem::path& path() const { return path_; }

 private:
  void switch_off(const std::string& why);
  std::filesystem::path path_;
  std::optional<Journal> journal_;
  int lock_fd_ = -1;  // the shared flock of path_.lock while the file is open: eviction leaves it alone
  std::string warning_;
  long found_ = 0, stored_ = 0;
};

// The key of a check's cache: the config (without its output directory, which changes no result) and the
// build: version, revision and the size and modification time of `build_file`, the binary the code runs from
// (running_executable() for the command line, the extension module for Python). Empty when that file cannot be
// identified: then no cache is safe, and none is used.
std::string stage_cache_key(const study::StudyConfig& config, const std::string& version, const std::string& revision,
                            const std::filesystem::path& build_file);

// The running executable (/proc/self/exe); empty where it cannot be read.
std::filesystem::path running_executable();

}  // namespace seareq::io
