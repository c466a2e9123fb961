#pragma once
// The resume journal of `seareq run` (issue 16 item 2): every finished chunk of every stage's trials
// (study/executor.hpp), packed, in one SQLite file beside the results directory, DIR.journal.sqlite. A run
// starts a fresh journal; `--resume` reopens it, refuses it when it was written for another config (or by
// another build of seareq), and takes its chunks instead of running them, so the resumed run writes the same
// files as an uninterrupted one. Each chunk is one SQLite transaction (WAL, synchronous=NORMAL): a kill at any
// moment, SIGKILL included and during a write, leaves every chunk stored whole or not at all. The journal is
// removed once the results directory is in place.
//
// Why SQLite: its commit is atomic and survives a killed process without any code of ours (a hand-written
// append-only file would need its own checksums, torn-write handling and recovery); one file, readable with
// the sqlite3 shell (tables meta(key, value) and chunks(stage, begin, end, data), data the chunk's doubles and
// then one check word, the FNV-1a 64 of their bytes: a chunk whose word is wrong, edited or damaged inside a page
// SQLite still reads, is taken as absent and runs again). A --resume of a journal SQLite finds damaged is
// refused (InputError) as one of another config is.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "seareq/core/error.hpp"
#include "seareq/study/executor.hpp"

struct sqlite3;

namespace seareq::io {

// The SQLite failures a caller may handle apart from any other EnvironmentError: another connection held the
// file's lock past the busy timeout (SQLITE_BUSY, SQLITE_LOCKED), or the file is not (or no longer) an SQLite
// database (SQLITE_NOTADB, SQLITE_CORRUPT).
class JournalBusy : public EnvironmentError {
 public:
  using EnvironmentError::EnvironmentError;
};
class JournalDamaged : public EnvironmentError {
 public:
  using EnvironmentError::EnvironmentError;
};

class Journal final : public study::ChunkStore {
 public:
  // DIR.journal.sqlite for the results directory DIR.
  static std::filesystem::path path_for(const std::filesystem::path& results_dir);

  // resume == false: a new journal for the run identified by key (any old one is removed). resume == true:
  // the existing journal; InputError (key '--resume') when there is none or its key differs. EnvironmentError
  // when SQLite cannot open or write it.
  Journal(const std::filesystem::path& path, const std::string& key, bool resume);

  // The stage cache's open (stage_cache.hpp), safe while other processes use the same file: never removes a
  // file; creates it when absent; in one BEGIN IMMEDIATE transaction creates the tables, stores key when the
  // file has none, and empties it when it holds another key. JournalBusy / JournalDamaged (also when SQLite's
  // quick_check finds the file damaged: cut short, or overwritten inside its pages) / EnvironmentError.
  struct Shared {};
  Journal(const std::filesystem::path& path, const std::string& key, Shared);
  ~Journal() override;
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  std::optional<std::vector<double>> find(const std::string& stage, long begin, long end) override;
  void put(const std::string& stage, long begin, long end, const std::vector<double>& data) override;

  long chunks() const;  // stored chunks
  // resume == false and an earlier run's journal was there: it was removed (the caller warns, naming path()).
  bool replaced_earlier() const { return replaced_earlier_; }
  const std::filesystem::path& path() const { return path_; }

  // Closes and deletes the journal (the run's results are in place: nothing is left to resume).
  void remove();

 private:
  void open(int busy_timeout_ms);
  void open_own(const std::string& key, bool resume);  // the run's open (Journal(…, resume)) but for its refusal
  void open_shared_once(const std::string& key);  // the shared open's one attempt (Journal(…, Shared))
  void exec(const char* sql);
  std::filesystem::path path_;
  sqlite3* db_ = nullptr;
  bool replaced_earlier_ = false;
};

// The key a run's journal is written for: the config's hash (as manifest.json's config_fnv1a64) and the build.
std::string journal_key(const std::string& config_toml, const std::string& version, const std::string& revision);

}  // namespace seareq::io
