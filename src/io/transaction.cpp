#include "seareq/io/transaction.hpp"

#include <fcntl.h>
#include <linux/fs.h>  // RENAME_EXCHANGE
#include <stdio.h>     // renameat2
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <random>
#include <set>
#include <system_error>

#include "seareq/core/error.hpp"

namespace seareq::io {
namespace fs = std::filesystem;
namespace {

std::string errno_text(int error) { return std::strerror(error); }

// 'text' (built by append: GCC 12's -Wrestrict misfires on a short literal + a temporary string, bug 105329).
std::string quoted(const std::string& text) { return std::string(1, '\'').append(text).append(1, '\''); }

// .<name><suffix>
std::string hidden(const fs::path& dir, const std::string& suffix) {
  return std::string(1, '.').append(dir.filename().string()).append(suffix);
}

// DIR as one absolute name: no trailing '/', no '.' or '..' components, a symlink to a directory resolved.
fs::path normalised(const fs::path& dir, const std::string& key) {
  if (dir.empty()) throw InputError(key, "''", "a directory path");
  std::error_code ec;
  fs::path p = fs::absolute(dir, ec).lexically_normal();
  if (ec) throw InputError(key, quoted(dir.string()), "a directory path (" + ec.message() + ")");
  if (p.filename().empty()) p = p.parent_path();
  std::error_code missing;  // a DIR that does not exist yet is no symlink
  if (fs::is_symlink(p, missing)) p = fs::weakly_canonical(p, ec);
  if (ec || p == p.root_path() || p.filename() == "..")
    throw InputError(key, quoted(dir.string()), "a directory below the root, not '/'");
  return p;
}

fs::path beside(const fs::path& dir, const std::string& suffix) {
  return dir.parent_path() / hidden(dir, suffix);
}

bool writable(const fs::path& p) { return access(p.c_str(), W_OK | X_OK) == 0; }

// The checks that must pass before any work; creates the parent when it is missing.
// Whether every entry of dir is one of `names` (and there is at least one name to compare with).
bool holds_only(const fs::path& dir, const std::vector<std::string>& names) {
  if (names.empty()) return false;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
    if (std::find(names.begin(), names.end(), e.path().filename().string()) == names.end()) return false;
  return !ec;
}

fs::path prepare(const fs::path& requested, const std::string& key, const std::vector<std::string>& own_files) {
  const fs::path dir = normalised(requested, key);
  const std::string shown = quoted(requested.string());
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (fs::exists(status)) {
    if (!fs::is_directory(status))
      throw InputError(key, shown, "a directory (or a path to create); it exists and is not a directory");
    const bool marked = fs::exists(dir / kResultsMarker, ec);
    if (marked && !own_files.empty()) {
      for (const std::string& name : marked_files(dir))
        if (std::find(own_files.begin(), own_files.end(), name) == own_files.end())
          throw InputError(key, shown,
                           "a directory for " + own_files.front() + " and its companions; it holds another seareq "
                           "command's results (" + name + "), which this command would replace: choose another");
    }
    if (!marked && !fs::is_empty(dir, ec) && !holds_only(dir, own_files))
      throw InputError(key, shown,
                       "an empty directory or one written by `seareq run` (it holds files but no " +
                           std::string(kResultsMarker) + " marker: seareq does not touch other programs' files)");
    if (!writable(dir)) throw InputError(key, shown, "a writable directory; it is read-only");
  }
  const fs::path parent = dir.parent_path();
  if (!fs::exists(parent, ec)) {
    fs::create_directories(parent, ec);
    if (ec) throw InputError(key, shown, "a directory that can be created (" + parent.string() + ": " + ec.message() + ")");
  } else if (!fs::is_directory(parent, ec)) {
    throw InputError(key, shown, "a path whose parent is a directory; " + parent.string() + " is not one");
  }
  if (!writable(parent))
    throw InputError(key, shown, "a directory in a writable place; " + parent.string() + " is read-only");
  return dir;
}

std::string unique_suffix() {
  std::random_device device;  // not a result's randomness: only a name no other process picks
  std::uniform_int_distribution<unsigned> draw;
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%ld-%08x", static_cast<long>(getpid()), draw(device));
  return buffer;
}

// Leftovers of an earlier run on dir that was killed: staging and set-aside directories.
void remove_stale(const fs::path& dir) {
  const std::string staging = hidden(dir, ".seareq-staging-");
  const std::string old = hidden(dir, ".seareq-old-");
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir.parent_path(), ec)) {
    const std::string name = e.path().filename().string();
    if (name.starts_with(staging) || name.starts_with(old)) fs::remove_all(e.path(), ec);
  }
}

void sync_path(const fs::path& p, const std::string& what) {
  const int fd = open(p.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || fsync(fd) != 0) {
    const int error = errno;
    if (fd >= 0) close(fd);
    throw EnvironmentError("cannot flush " + what + " " + p.string() + " to disk: " + errno_text(error));
  }
  close(fd);
}

void write_marker(const fs::path& staging, const std::vector<std::string>& names) {
  std::ofstream out(staging / kResultsMarker, std::ios::binary | std::ios::trunc);
  out << "# seareq results directory. The files seareq wrote here (a later run replaces them; others stay):\n";
  for (const std::string& n : names) out << n << '\n';
  out.flush();
  if (!out) throw EnvironmentError("cannot write " + (staging / kResultsMarker).string());
}

}  // namespace

DirLock::DirLock(const fs::path& requested, const std::string& key) {
  const fs::path dir = normalised(requested, key);
  const fs::path lock = beside(dir, ".seareq-lock");
  fd_ = open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw InputError(key, quoted(dir.string()), "a directory in a writable place (cannot create " + lock.string() +
                                                        ": " + errno_text(errno) + ")");
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    close(fd_);
    if (error == EWOULDBLOCK)
      throw EnvironmentError(dir.string() + ": another seareq command (run, check or converge) is writing this "
                             "directory; wait for it to finish or choose another");
    throw EnvironmentError("cannot lock " + lock.string() + ": " + errno_text(error));
  }
}

DirLock::~DirLock() {
  if (fd_ >= 0) close(fd_);  // releases the flock; the lock file stays (removing it would race another run)
}

std::vector<std::string> marked_files(const fs::path& dir) {
  std::vector<std::string> names;
  std::ifstream in(dir / kResultsMarker);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') names.push_back(line);
  return names;
}

ResultsTransaction::ResultsTransaction(const fs::path& dir, const std::string& key,
                                       const std::vector<std::string>& own_files)
    : dir_(prepare(dir, key, own_files)), own_files_(own_files), lock_(dir_, key) {
  remove_stale(dir_);
  staging_ = beside(dir_, ".seareq-staging-" + unique_suffix());
  std::error_code ec;
  if (!fs::create_directory(staging_, ec) || ec)
    throw EnvironmentError("cannot create " + staging_.string() + ": " + (ec ? ec.message() : "it exists"));
}

ResultsTransaction::~ResultsTransaction() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void ResultsTransaction::commit() {
  std::vector<std::string> staged;
  for (const fs::directory_entry& e : fs::directory_iterator(staging_)) staged.push_back(e.path().filename().string());
  std::sort(staged.begin(), staged.end());

  // The files of DIR seareq did not write stay: hard links in the new directory keep them in both at every instant.
  std::error_code ec;
  const bool replacing = fs::exists(dir_, ec);
  if (replacing) {
    const std::vector<std::string> old = marked_files(dir_);
    std::set<std::string> ours(old.begin(), old.end());
    if (!fs::exists(dir_ / kResultsMarker, ec)) ours.insert(own_files_.begin(), own_files_.end());  // see prepare
    for (const fs::directory_entry& e : fs::directory_iterator(dir_)) {
      const std::string name = e.path().filename().string();
      if (name == kResultsMarker || ours.contains(name)) continue;
      if (std::binary_search(staged.begin(), staged.end(), name))
        throw EnvironmentError(e.path().string() + " was not written by seareq and would be replaced; move it away");
      if (e.is_directory(ec) && !e.is_symlink(ec))
        throw EnvironmentError(e.path().string() + " is a directory seareq did not write; move it away");
      if (link(e.path().c_str(), (staging_ / name).c_str()) != 0)
        throw EnvironmentError("cannot keep " + e.path().string() + " in the new results: " + errno_text(errno));
    }
  }
  write_marker(staging_, staged);
  for (const std::string& name : staged) sync_path(staging_ / name, "file");
  sync_path(staging_ / kResultsMarker, "file");
  sync_path(staging_, "directory");

  if (!replacing) {
    if (std::rename(staging_.c_str(), dir_.c_str()) != 0)
      throw EnvironmentError("cannot move the results into " + dir_.string() + ": " + errno_text(errno));
  } else if (renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) != 0) {
    if (errno != EINVAL && errno != ENOSYS)
      throw EnvironmentError("cannot move the results into " + dir_.string() + ": " + errno_text(errno));
    // No atomic exchange on this file system: DIR aside, the new one in, as two renames.
    const fs::path aside = beside(dir_, ".seareq-old-" + unique_suffix());
    if (std::rename(dir_.c_str(), aside.c_str()) != 0)
      throw EnvironmentError("cannot move " + dir_.string() + " aside: " + errno_text(errno));
    if (std::rename(staging_.c_str(), dir_.c_str()) != 0) {
      const int error = errno;
      std::rename(aside.c_str(), dir_.c_str());  // put the old results back
      throw EnvironmentError("cannot move the results into " + dir_.string() + ": " + errno_text(error));
    }
    std::rename(aside.c_str(), staging_.c_str());
  }
  committed_ = true;
  if (const int fd = open(dir_.parent_path().c_str(), O_RDONLY | O_CLOEXEC); fd >= 0) {
    fsync(fd);  // the rename itself on disk; the results are in place whatever this returns
    close(fd);
  }
  if (replacing) {
    fs::remove_all(staging_, ec);  // the old results, now under the staging name
    if (ec) std::cerr << "seareq: warning: could not remove the old results " << staging_.string() << ": " << ec.message() << '\n';
  }
}

}  // namespace seareq::io
