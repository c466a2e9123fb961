// The resume journal (io/journal.hpp): chunks come back bit for bit, a journal of another run is refused, and a
// process killed (SIGKILL) while it writes chunks leaves a journal whose every chunk is whole.
#include "seareq/io/journal.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>
#include <thread>

#include "seareq/core/error.hpp"

namespace seareq::io {
namespace {
namespace fs = std::filesystem;

class JournalTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("seareq_journal_test_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// Chunk i of the kill test: 40 000 doubles (320 kB: a write takes a while) that say which chunk they are.
std::vector<double> chunk_data(long i) {
  std::vector<double> data(40000);
  for (std::size_t k = 0; k < data.size(); ++k) data[k] = static_cast<double>(i) + std::sqrt(static_cast<double>(k));
  return data;
}

TEST_F(JournalTest, ChunksComeBackBitForBitAfterReopening) {
  const fs::path path = Journal::path_for(dir_ / "out");
  EXPECT_EQ(path, dir_ / "out.journal.sqlite");
  const std::vector<double> data{1.0, -0.0, 1e-300, NAN, 0.1 + 0.2};
  {
    Journal j(path, "key A", false);
    EXPECT_FALSE(j.find("round I", 0, 5));
    j.put("round I", 0, 5, data);
    j.put("round I", 5, 7, {2.0});
  }
  Journal j(path, "key A", true);
  EXPECT_EQ(j.chunks(), 2);
  const auto back = j.find("round I", 0, 5);
  ASSERT_TRUE(back);
  ASSERT_EQ(back->size(), data.size());
  EXPECT_EQ(std::memcmp(back->data(), data.data(), data.size() * sizeof(double)), 0);
  EXPECT_FALSE(j.find("round I", 0, 6)) << "a chunk of other bounds is another chunk";
  EXPECT_FALSE(j.find("round II", 0, 5));
  j.remove();
  EXPECT_FALSE(fs::exists(path));
}

TEST_F(JournalTest, AFreshRunStartsAnEmptyJournal) {
  const fs::path path = dir_ / "out.journal.sqlite";
  Journal(path, "key A", false).put("sample", 0, 1, {1.0});
  Journal j(path, "key B", false);
  EXPECT_EQ(j.chunks(), 0);
}

TEST_F(JournalTest, AResumeOfAnotherConfigOrWithoutAJournalIsRefused) {
  const fs::path path = dir_ / "out.journal.sqlite";
  try {
    Journal(path, "key A", true);
    FAIL() << "no journal: refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--resume"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("there is none"), std::string::npos) << e.what();
  }
  Journal(path, "config 0123, seareq 0.1.0 (abc)", false).put("sample", 0, 1, {1.0});
  try {
    Journal(path, "config 4567, seareq 0.1.0 (abc)", true);
    FAIL() << "another config: refused";
  } catch (const InputError& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find("config 0123"), std::string::npos) << text;
    EXPECT_NE(text.find("config 4567"), std::string::npos) << text;
    EXPECT_NE(text.find("without --resume"), std::string::npos) << text;
  }
  EXPECT_EQ(Journal(path, "config 0123, seareq 0.1.0 (abc)", true).chunks(), 1) << "the refusal changed nothing";
}

// Sets the data of every chunk of the file to `bytes` (another connection, as a user editing the file would).
void overwrite_chunks(const fs::path& path, const std::string& bytes) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* stmt = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, "UPDATE chunks SET data = ?1", -1, &stmt, nullptr), SQLITE_OK);
  sqlite3_bind_blob(stmt, 1, bytes.data(), static_cast<int>(bytes.size()), SQLITE_TRANSIENT);
  EXPECT_EQ(sqlite3_step(stmt), SQLITE_DONE);
  sqlite3_finalize(stmt);
  sqlite3_close(db);
}

// A chunk edited in the file (or damaged inside a page SQLite still reads) would unpack as garbage: its check
// word no longer matches, so it is absent and runs again; put() then replaces it. The stage cache is a Journal
// too, so the same holds for it.
TEST_F(JournalTest, AnEditedChunkIsAbsentAndIsReplaced) {
  const fs::path path = dir_ / "out.journal.sqlite";
  const std::vector<double> data{1.0, 2.0, 3.0};
  Journal(path, "key A", false).put("round I", 0, 3, data);
  for (const std::string& edit : {std::string(24, '\0'), std::string(32, '\x7f'), std::string(5, 'x'), std::string()}) {
    SCOPED_TRACE(edit.size());
    overwrite_chunks(path, edit);
    Journal j(path, "key A", true);
    EXPECT_EQ(j.chunks(), 1);
    EXPECT_FALSE(j.find("round I", 0, 3));
    j.put("round I", 0, 3, data);
    const auto back = j.find("round I", 0, 3);
    ASSERT_TRUE(back);
    EXPECT_EQ(*back, data);
  }
}

// A journal SQLite cannot read (truncated to half: "database disk image is malformed") is refused by --resume
// as bad input naming it, as one of another config is; a run without --resume replaces it.
TEST_F(JournalTest, AResumeOfADamagedJournalIsRefused) {
  const fs::path path = dir_ / "out.journal.sqlite";
  {
    Journal j(path, "key A", false);
    for (long i = 0; i < 20; ++i) j.put("round I", i * 1000, (i + 1) * 1000, chunk_data(i));
  }  // closing checkpoints the WAL into the file
  ASSERT_FALSE(fs::exists(path.string() + "-wal"));
  fs::resize_file(path, fs::file_size(path) / 2);
  try {
    Journal(path, "key A", true);
    FAIL() << "a damaged journal was resumed";
  } catch (const InputError& e) {
    const std::string text = e.what();
    EXPECT_EQ(text.rfind("--resume: '" + path.string() + "'", 0), 0u) << text;
    EXPECT_NE(text.find("damaged"), std::string::npos) << text;
    EXPECT_NE(text.find("without --resume"), std::string::npos) << text;
  }
  EXPECT_EQ(Journal(path, "key A", false).chunks(), 0);
}

// A child writes chunks as fast as it can and is killed with SIGKILL at a random moment, five times, each
// child continuing the journal of the last: whatever the moment (mostly inside a write, which is nearly all the
// child does), every chunk in the journal is whole and the journal opens.
TEST_F(JournalTest, AKillDuringItsOwnWriteLeavesOnlyWholeChunks) {
  const fs::path path = dir_ / "out.journal.sqlite";
  Journal(path, "key", false);
  const unsigned seed = static_cast<unsigned>(std::random_device{}());
  std::mt19937 rng(seed);
  SCOPED_TRACE("seed " + std::to_string(seed));
  long next = 0;
  for (int kill = 0; kill < 5; ++kill) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      Journal j(path, "key", true);
      for (long i = next;; ++i) j.put("stage", i, i + 1, chunk_data(i));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50 + rng() % 250));
    ::kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the child was killed, not ended";
    Journal j(path, "key", true);
    long found = 0;
    for (long i = 0; i < next + 100000; ++i) {
      const auto data = j.find("stage", i, i + 1);
      if (!data) break;
      ASSERT_EQ(*data, chunk_data(i)) << "chunk " << i << " after kill " << kill;
      ++found;
    }
    EXPECT_EQ(j.chunks(), found) << "the chunks stored are 0 … n−1, every one whole";
    EXPECT_GE(found, next) << "no chunk committed before is lost";
    next = found;
  }
  EXPECT_GT(next, 0) << "the children wrote something";
}

}  // namespace
}  // namespace seareq::io
