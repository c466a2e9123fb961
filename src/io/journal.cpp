#include "seareq/io/journal.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <system_error>
#include <thread>

#include "seareq/core/error.hpp"
#include "seareq/io/config.hpp"

namespace seareq::io {
namespace fs = std::filesystem;
namespace {

std::string quoted(const fs::path& p) { return std::string(1, '\'').append(p.string()).append(1, '\''); }

// The error of db's last call, as the exception its primary result code calls for (journal.hpp).
[[noreturn]] void throw_sqlite(sqlite3* db, const std::string& message) {
  switch (db != nullptr ? sqlite3_errcode(db) & 0xff : SQLITE_NOMEM) {
    case SQLITE_BUSY:
    case SQLITE_LOCKED: throw JournalBusy(message);
    case SQLITE_NOTADB:
    case SQLITE_CORRUPT: throw JournalDamaged(message);
    default: throw EnvironmentError(message);
  }
}

// A prepared statement, finalized on every path out.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK)
      throw_sqlite(db, std::string("journal: ") + sqlite3_errmsg(db));
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  sqlite3_stmt* get() { return stmt_; }
  void text(int i, const std::string& v) { check(sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT)); }
  void integer(int i, long v) { check(sqlite3_bind_int64(stmt_, i, v)); }
  void blob(int i, const std::vector<double>& v) {
    check(sqlite3_bind_blob64(stmt_, i, v.data(), v.size() * sizeof(double), SQLITE_STATIC));
  }
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw_sqlite(db_, std::string("journal: ") + sqlite3_errmsg(db_));
  }

 private:
  void check(int rc) {
    if (rc != SQLITE_OK) throw_sqlite(db_, std::string("journal: ") + sqlite3_errmsg(db_));
  }
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

// FNV-1a over a chunk's bytes: its check word (journal.hpp), stored after its doubles.
std::uint64_t check_word(const double* data, std::size_t count) {
  std::uint64_t h = 14695981039346656037ull;
  const auto* bytes = reinterpret_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < count * sizeof(double); ++k) {
    h ^= bytes[k];
    h *= 1099511628211ull;
  }
  return h;
}

void remove_files(const fs::path& path) {
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(path.string() + suffix, ec);
}

}  // namespace

fs::path Journal::path_for(const fs::path& results_dir) {
  fs::path dir = fs::absolute(results_dir).lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();
  return dir.parent_path() / (dir.filename().string() + ".journal.sqlite");
}

std::string journal_key(const std::string& config_toml, const std::string& version, const std::string& revision) {
  return "config " + fnv1a64_hex(config_toml) + ", seareq " + version + " (" + revision + ")";
}

Journal::Journal(const fs::path& path, const std::string& key, bool resume) : path_(path) {
  std::error_code ec;
  if (resume && !fs::exists(path, ec))
    throw InputError("--resume", quoted(path),
                     "the journal of a stopped run on this results directory; there is none (the run finished, or "
                     "never started: run without --resume)");
  if (!resume) {
    replaced_earlier_ = fs::exists(path, ec);
    remove_files(path);
  }
  try {
    open_own(key, resume);
  } catch (const JournalDamaged& e) {
    if (!resume) throw;
    throw InputError("--resume", quoted(path),
                     std::string("a journal SQLite can read; it is damaged (") + e.what() +
                         "): run without --resume to start over");
  }
}

void Journal::open_own(const std::string& key, bool resume) {
  open(2000);
  try {
    exec("CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL)");
    exec("CREATE TABLE IF NOT EXISTS chunks(stage TEXT NOT NULL, begin INTEGER NOT NULL, end INTEGER NOT NULL, "
         "data BLOB NOT NULL, PRIMARY KEY(stage, begin))");
    Statement read(db_, "SELECT value FROM meta WHERE key = 'run'");
    const bool has_key = read.step();
    const std::string stored = has_key ? reinterpret_cast<const char*>(sqlite3_column_text(read.get(), 0)) : "";
    if (resume && stored != key)
      throw InputError("--resume", quoted(path_),
                       "a journal of the same study; it was written for " + (has_key ? stored : "(no run)") +
                           ", this run is " + key + " (run without --resume to start over)");
    if (!has_key) {
      Statement write(db_, "INSERT INTO meta(key, value) VALUES('run', ?1)");
      write.text(1, key);
      write.step();
    }
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

// The cache's writers wait for each other: a chunk's write is short, a check writes a few.
// SQLite can answer SQLITE_BUSY at once, without the busy handler, while another process turns the same new file
// into a WAL database (seen with 8 checks started together on an empty cache): the open is retried for up to 5 s,
// the busy timeout's own bound, before JournalBusy reaches the caller.
Journal::Journal(const fs::path& path, const std::string& key, Shared) : path_(path) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  for (;;) {
    try {
      open_shared_once(key);
      return;
    } catch (const JournalBusy&) {
      if (std::chrono::steady_clock::now() >= give_up) throw;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
}

void Journal::open_shared_once(const std::string& key) {
  open(5000);
  try {
    // IMMEDIATE: the write lock from the start, so two first opens of an empty file do not both create it.
    exec("BEGIN IMMEDIATE");
    // A file cut short or overwritten inside its pages may still open and read its first pages: the check
    // finds it now (it reads every page once, milliseconds for a cache file) rather than at a later chunk.
    {
      Statement check(db_, "PRAGMA quick_check(1)");
      const std::string verdict = check.step() ? reinterpret_cast<const char*>(sqlite3_column_text(check.get(), 0)) : "";
      if (verdict != "ok") throw JournalDamaged("journal " + path_.string() + ": " + verdict);
    }
    exec("CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL)");
    exec("CREATE TABLE IF NOT EXISTS chunks(stage TEXT NOT NULL, begin INTEGER NOT NULL, end INTEGER NOT NULL, "
         "data BLOB NOT NULL, PRIMARY KEY(stage, begin))");
    Statement insert(db_, "INSERT OR IGNORE INTO meta(key, value) VALUES('run', ?1)");
    insert.text(1, key);
    insert.step();
    std::string stored;
    {
      Statement read(db_, "SELECT value FROM meta WHERE key = 'run'");
      if (read.step()) stored = reinterpret_cast<const char*>(sqlite3_column_text(read.get(), 0));
    }
    if (stored != key) {  // written for another key under the same hash
      exec("DELETE FROM chunks");
      Statement update(db_, "UPDATE meta SET value = ?1 WHERE key = 'run'");
      update.text(1, key);
      update.step();
    }
    exec("COMMIT");
  } catch (...) {
    sqlite3_close(db_);  // rolls back an open transaction
    db_ = nullptr;
    throw;
  }
}

void Journal::open(int busy_timeout_ms) {
  if (sqlite3_open_v2(path_.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) != SQLITE_OK) {
    const std::string why = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw EnvironmentError("cannot open the journal " + path_.string() + ": " + why);
  }
  try {
    sqlite3_busy_timeout(db_, busy_timeout_ms);
    // WAL: a commit appends to the log and is atomic against a killed process; NORMAL syncs at checkpoints
    // only (a power cut may lose the last chunks, never corrupt the file).
    exec("PRAGMA journal_mode=WAL");
    exec("PRAGMA synchronous=NORMAL");
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

Journal::~Journal() { sqlite3_close(db_); }

void Journal::exec(const char* sql) {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string why = message != nullptr ? message : sqlite3_errmsg(db_);
    sqlite3_free(message);
    throw_sqlite(db_, "cannot write the journal " + path_.string() + ": " + why);
  }
}

std::optional<std::vector<double>> Journal::find(const std::string& stage, long begin, long end) {
  Statement s(db_, "SELECT data FROM chunks WHERE stage = ?1 AND begin = ?2 AND end = ?3");
  s.text(1, stage);
  s.integer(2, begin);
  s.integer(3, end);
  if (!s.step()) return std::nullopt;
  // A chunk whose length or check word is wrong (the file edited, or damaged inside a page SQLite still reads) is
  // taken as absent: the chunk runs again, and put() replaces it. Unpacking it would read garbage.
  const auto bytes = static_cast<std::size_t>(sqlite3_column_bytes(s.get(), 0));
  if (bytes < sizeof(double) || bytes % sizeof(double) != 0) return std::nullopt;
  std::vector<double> data(bytes / sizeof(double));
  std::memcpy(data.data(), sqlite3_column_blob(s.get(), 0), bytes);
  std::uint64_t stored = 0;
  std::memcpy(&stored, &data.back(), sizeof stored);
  data.pop_back();
  if (stored != check_word(data.data(), data.size())) return std::nullopt;
  return data;
}

void Journal::put(const std::string& stage, long begin, long end, const std::vector<double>& data) {
  Statement s(db_, "INSERT OR REPLACE INTO chunks(stage, begin, end, data) VALUES(?1, ?2, ?3, ?4)");
  s.text(1, stage);
  s.integer(2, begin);
  s.integer(3, end);
  std::vector<double> stored(data.size() + 1);
  std::copy(data.begin(), data.end(), stored.begin());
  const std::uint64_t word = check_word(data.data(), data.size());
  std::memcpy(&stored.back(), &word, sizeof word);
  s.blob(4, stored);
  try {
    s.step();  // one statement: its own transaction, committed when it returns
  } catch (const EnvironmentError&) {  // as any write that fails (disk full, read-only, I/O error)
    throw_sqlite(db_, "cannot write the journal " + path_.string() + ": " + sqlite3_errmsg(db_));
  }
}

long Journal::chunks() const {
  sqlite3_stmt* stmt = nullptr;
  long n = 0;
  if (sqlite3_prepare_v2(db_, "SELECT count(*) FROM chunks", -1, &stmt, nullptr) == SQLITE_OK &&
      sqlite3_step(stmt) == SQLITE_ROW)
    n = sqlite3_column_int64(stmt, 0);
  sqlite3_finalize(stmt);
  return n;
}

void Journal::remove() {
  sqlite3_close(db_);
  db_ = nullptr;
  remove_files(path_);
}

}  // namespace seareq::io
