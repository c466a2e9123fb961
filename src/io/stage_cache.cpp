#include "seareq/io/stage_cache.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <system_error>

#include "seareq/core/error.hpp"
#include "seareq/io/config.hpp"

namespace seareq::io {
namespace fs = std::filesystem;
namespace {

constexpr const char* kPrefix = "check-";
constexpr const char* kSuffix = ".sqlite";

// Which cache files are in use: a check holds a shared flock on FILE.lock beside its FILE while it has FILE
// open (a separate file, because closing any descriptor of the database itself would drop SQLite's own POSIX
// locks of this process). Eviction removes a file only under an exclusive lock taken without waiting, and
// removes the lock file before letting go, so an opener that locked it meanwhile sees a stale file and retries.
fs::path lock_path(const fs::path& file) { return file.string() + ".lock"; }

bool same_file(int fd, const fs::path& path) {
  struct stat opened {}, named {};
  return fstat(fd, &opened) == 0 && stat(path.c_str(), &named) == 0 && opened.st_ino == named.st_ino &&
         opened.st_dev == named.st_dev;
}

// The shared lock of `file` in use; -1 when the lock file cannot be made (then eviction may remove it).
int lock_in_use(const fs::path& file) {
  const fs::path lock = lock_path(file);
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) return -1;
    if (flock(fd, LOCK_SH) == 0 && same_file(fd, lock)) return fd;
    close(fd);  // removed by an eviction between open and flock: take the new one
  }
  return -1;
}

void remove_cache_file(const fs::path& path) {
  std::error_code ec;
  for (const char* extra : {"", "-wal", "-shm", "-journal"}) fs::remove(path.string() + extra, ec);
}

// Removes `file` unless a check has it open.
void evict_unless_in_use(const fs::path& file) {
  const fs::path lock = lock_path(file);
  const int fd = open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return;
  if (flock(fd, LOCK_EX | LOCK_NB) == 0 && same_file(fd, lock)) {
    remove_cache_file(file);
    std::error_code ec;
    fs::remove(lock, ec);
  }
  close(fd);
}

// Least recently used first out: a file's modification time is set when a check opens it.
void keep_newest(const fs::path& dir, const fs::path& in_use) {
  std::error_code ec;
  std::vector<std::pair<fs::file_time_type, fs::path>> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(kPrefix, 0) != 0 || !name.ends_with(kSuffix) || e.path() == in_use) continue;
    files.emplace_back(e.last_write_time(ec), e.path());
  }
  std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t k = StageCache::kKeptFiles - 1; k < files.size(); ++k) evict_unless_in_use(files[k].second);
}

}  // namespace

fs::path StageCache::default_dir() {
  const auto env = [](const char* name) -> std::string {
    const char* v = std::getenv(name);
    return v != nullptr ? v : "";
  };
  if (const std::string d = env("SEAREQ_CACHE_DIR"); !d.empty()) return d;
  if (const std::string d = env("XDG_CACHE_HOME"); !d.empty()) return fs::path(d) / "seareq";
  if (const std::string d = env("HOME"); !d.empty()) return fs::path(d) / ".cache" / "seareq";
  return {};
}

StageCache::StageCache(const fs::path& dir, const std::string& key)
    : path_(dir / (kPrefix + fnv1a64_hex(key) + kSuffix)) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    switch_off("cannot create " + dir.string() + ": " + ec.message());
    return;
  }
  lock_fd_ = lock_in_use(path_);
  if (lock_fd_ < 0) {
    switch_off("cannot lock " + lock_path(path_).string());
    return;
  }
  // Never removes the file while another check may hold it open: the shared open creates it or reuses it, and
  // empties it when another key wrote it (journal.hpp).
  try {
    try {
      journal_.emplace(path_, key, Journal::Shared{});
    } catch (const JournalDamaged& e) {  // not a readable SQLite file: start it afresh, and say so
      journal_.reset();
      remove_cache_file(path_);
      journal_.emplace(path_, key, Journal::Shared{});
      const std::string what = e.what();  // "...journal PATH: SQLite's reason": the reason alone
      const std::size_t colon = what.rfind(": ");
      warning_ = "the stage cache file " + path_.string() + " was damaged (" +
                 (colon == std::string::npos ? what : what.substr(colon + 2)) +
                 "): it is started afresh, stages 1-3 are computed";
    }
  } catch (const JournalBusy& e) {  // locked by another process past the busy timeout: not damaged, left alone
    switch_off(std::string(e.what()) + "; another process holds the file locked");
    return;
  } catch (const EnvironmentError& e) {
    switch_off(e.what());
    return;
  }
  fs::last_write_time(path_, fs::file_time_type::clock::now(), ec);
  keep_newest(dir, path_);
}

StageCache::~StageCache() {
  journal_.reset();  // the database closed before its lock goes
  if (lock_fd_ >= 0) close(lock_fd_);
}

void StageCache::switch_off(const std::string& why) {
  journal_.reset();
  warning_ = "the stage cache is off (" + why + "): stages 1-3 are computed";
}

std::optional<std::vector<double>> StageCache::find(const std::string& stage, long begin, long end) {
  if (!journal_) return std::nullopt;
  try {
    std::optional<std::vector<double>> data = journal_->find(stage, begin, end);
    if (data) ++found_;
    return data;
  } catch (const EnvironmentError& e) {
    switch_off(e.what());
    return std::nullopt;
  }
}

void StageCache::put(const std::string& stage, long begin, long end, const std::vector<double>& data) {
  if (!journal_) return;
  try {
    journal_->put(stage, begin, end, data);
    ++stored_;
  } catch (const EnvironmentError& e) {
    switch_off(e.what());
  }
}

std::string stage_cache_key(const study::StudyConfig& config, const std::string& version, const std::string& revision,
                            const fs::path& build_file) {
  if (build_file.empty()) return "";
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(build_file, ec);
  if (ec) return "";
  const auto modified = fs::last_write_time(build_file, ec);
  if (ec) return "";
  study::StudyConfig alone = config;
  alone.output_dir.clear();
  return "check stages, config " + fnv1a64_hex(to_toml(alone)) + ", seareq " + version + " (" + revision + "), " +
         build_file.string() + " " + std::to_string(size) + " bytes, modified " +
         std::to_string(modified.time_since_epoch().count());
}

fs::path running_executable() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path{} : exe;
}

}  // namespace seareq::io
