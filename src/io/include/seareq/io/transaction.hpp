#pragma once
// A run's results directory as a transaction (issue 12): a run either replaces DIR whole with its own
// complete set of files, or leaves DIR as it was.
//
// How. The constructor checks DIR before any work (what it is, that its parent can be written) and takes an
// exclusive flock on the lock file `.<name>.seareq-lock` beside DIR, so a second run on DIR is refused at
// once. Every file of the run is written into a private staging directory beside DIR,
// `.<name>.seareq-staging-<pid>-<random>`. commit() hard-links into the staging directory the files of DIR
// that seareq did not write (so a user's notes survive), writes the marker `.seareq-results` (the list of
// files seareq wrote) last, flushes everything to disk, then swaps the staging directory and DIR with one
// renameat2(RENAME_EXCHANGE) (a plain rename() when DIR does not exist yet), and removes the old directory,
// now under the staging name.
//
// Crash consistency. The only operation that changes what the name DIR refers to is that one rename, which
// the kernel performs atomically: at every instant DIR is either the complete old directory or the complete
// new one, and a reader never sees a mixture. A run that fails, is interrupted or killed before the rename
// leaves DIR untouched and at worst a stale staging directory; one killed after it leaves the new DIR and the
// old directory under a staging name. Both leftovers are hidden, carry seareq's name, and are removed by the
// next run on DIR while it holds the lock (a staging directory is only ever used under the lock, so one found
// then is stale). A file system without RENAME_EXCHANGE falls back to renaming DIR aside first; a crash
// between the two renames then leaves DIR absent with the old one kept aside as `.<name>.seareq-old-…`.
//
// What is refused, before any work (InputError, exit status 2): DIR that exists and is not a directory; a
// non-empty DIR without the marker (it is not seareq's: its files are never touched); DIR or its parent not
// writable, or a parent that cannot be created. A DIR locked by another run throws EnvironmentError.
//
// Fault injection for the tests: with SEAREQ_FAULT_AFTER_FILES=N in the environment, the process kills itself
// with SIGKILL after the N-th file written by write_file_atomically (a crash in the middle of the writes).

#include <filesystem>
#include <string>
#include <vector>

namespace seareq::io {

inline constexpr const char* kResultsMarker = ".seareq-results";

// An exclusive advisory lock (flock) on `.<name>.seareq-lock` beside dir, held for the object's lifetime.
// Throws EnvironmentError naming the directory when another process holds it, InputError when the lock file
// cannot be created (parent missing or read-only).
class DirLock {
 public:
  DirLock(const std::filesystem::path& dir, const std::string& key);
  ~DirLock();
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  int fd_ = -1;
};

// The names seareq wrote in dir, read from its marker; empty when dir has no marker.
std::vector<std::string> marked_files(const std::filesystem::path& dir);

class ResultsTransaction {
 public:
  // Checks dir (see above; `key` names the setting in messages, e.g. "-o" or "output.dir"), creates its parent,
  // takes the lock, removes stale staging directories of earlier runs and creates this run's.
  // `own_files`, for a command that writes a fixed set of files (check, converge): a DIR whose marker lists a
  // file not among them holds another command's results (a run's), which this one would replace whole, and is
  // refused (InputError); a DIR without a marker that holds only these names is this command's output from
  // before it wrote a marker, and is taken as seareq's.
  ResultsTransaction(const std::filesystem::path& dir, const std::string& key,
                     const std::vector<std::string>& own_files = {});
  // Without commit(): removes the staging directory; dir stays as it was.
  ~ResultsTransaction();
  ResultsTransaction(const ResultsTransaction&) = delete;
  ResultsTransaction& operator=(const ResultsTransaction&) = delete;

  // Where the run writes its files.
  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& dir() const { return dir_; }

  // Makes the staged files dir's (see above). Throws EnvironmentError when a step before the swap fails (dir
  // is then unchanged). A failure to remove the old directory after the swap is only reported on stderr.
  void commit();

 private:
  std::filesystem::path dir_;
  std::filesystem::path staging_;
  std::vector<std::string> own_files_;
  DirLock lock_;
  bool committed_ = false;
};

}  // namespace seareq::io
