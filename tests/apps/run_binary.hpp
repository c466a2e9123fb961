#pragma once
// Runs the built seareq binary (SEAREQ_BINARY) for the command-line tests: exit status, stdout and stderr,
// each captured separately, so a test can check that an error leaves stdout empty.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "support/files.hpp"

namespace seareq::test {

struct RunResult {
  int status = -1;  // exit status of the binary (-1 if it did not exit normally)
  std::string out;  // what it wrote on stdout
  std::string err;  // what it wrote on stderr
};

// Runs `seareq <args>` through the shell (args are shell words, quote them as on a command line).
inline RunResult run_seareq(const std::string& args) {
  RunResult result;
  std::string err_path = (std::filesystem::temp_directory_path() / "seareq_stderr_XXXXXX").string();
  const int fd = mkstemp(err_path.data());
  if (fd < 0) return result;
  close(fd);
  const std::string command = std::string("'") + SEAREQ_BINARY + "' " + args + " 2>'" + err_path + "'";
  if (FILE* pipe = popen(command.c_str(), "r"); pipe != nullptr) {
    std::array<char, 4096> buffer{};
    std::size_t count = 0;
    while ((count = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.out.append(buffer.data(), count);
    const int wait_status = pclose(pipe);
    result.status = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1;
  }
  std::ifstream err_file(err_path);
  std::ostringstream err_text;
  err_text << err_file.rdbuf();
  result.err = err_text.str();
  std::remove(err_path.c_str());
  return result;
}

// An empty directory of the temporary directory named by prefix, the process and the running test.
inline std::filesystem::path fresh_test_directory(const std::string& prefix) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      (prefix + std::to_string(getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Every file of a directory with its bytes (a directory's state, to compare before and after).
inline std::map<std::string, std::string> files_of(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files[e.path().filename().string()] = read_file(e.path());
  return files;
}

// Starts `seareq args...` as a child process (stdout and stderr to /dev/null), with `environment` (NAME, value)
// pairs added; returns its pid, for a test that signals it and waits for it.
inline pid_t spawn_seareq(const std::vector<std::string>& args,
                          const std::vector<std::pair<std::string, std::string>>& environment = {}) {
  const pid_t pid = fork();
  if (pid == 0) {
    for (const auto& [name, value] : environment) setenv(name.c_str(), value.c_str(), 1);
    std::vector<char*> argv{const_cast<char*>(SEAREQ_BINARY)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, STDOUT_FILENO);
    dup2(null, STDERR_FILENO);
    execv(SEAREQ_BINARY, argv.data());
    _exit(127);
  }
  return pid;
}

// What became of a child stopped by stop_with: its wait status and the seconds from the signal to its end.
struct Stopped {
  int wait_status = 0;     // as waitpid reports it (WIFEXITED, WEXITSTATUS); -1 when waitpid failed
  double waited_s = 0.0;   // from kill() to waitpid()'s return
  bool exited() const { return wait_status != -1 && WIFEXITED(wait_status); }
  int exit_status() const { return exited() ? WEXITSTATUS(wait_status) : -1; }
};

// Sends `signal` to the child `pid` (of spawn_seareq) and waits for it to end.
inline Stopped stop_with(pid_t pid, int signal) {
  kill(pid, signal);
  const auto sent = std::chrono::steady_clock::now();
  Stopped stopped;
  if (waitpid(pid, &stopped.wait_status, 0) != pid) stopped.wait_status = -1;
  stopped.waited_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  return stopped;
}

}  // namespace seareq::test
