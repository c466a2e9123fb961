#pragma once
// The seareq command line: one file per subcommand (cmd_<name>.cpp), each registering itself with
// SEAREQ_COMMAND so that adding a command never touches main.cpp.

#include <CLI/CLI.hpp>

#include <vector>

namespace seareq::app {

// Adds a subcommand, its options and its callback to the root app. The callback prints the command's
// output and throws seareq::InputError for a bad value (main reports it and exits with status 2).
using CommandSetup = void (*)(CLI::App& root);

struct CommandEntry {
  int order;  // position in --help
  CommandSetup setup;
};

std::vector<CommandEntry>& command_registry();

// The whole command line: the root's description, --version, the exit statuses, and every registered command.
void setup_root(CLI::App& root);

// The exit statuses of seareq (README.md "Exit status"; every error is one line `seareq: ...` on stderr).
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;     // a bad flag, config or path: nothing was written
inline constexpr int kExitEnvironment = 3;  // the machine refused: a write failed, disk full, out of memory, DIR locked
inline constexpr int kExitNoRequirement = 4;  // `run`: the study completed and its results are written, but it found
                                              // no requirement (status in requirements.json and on stdout)
inline constexpr int kExitInternal = 70;    // a bug in seareq: please report the message
// 130 and 143: stopped by SIGINT or SIGTERM (128 + the signal); the results directory is as it was.

// Thrown by a command that has done its work and must end with a status other than 0 (printed nothing more).
struct ExitWith {
  int status;
};

// The text for --help listing the statuses above.
inline constexpr const char* kExitStatusHelp =
    "Exit status: 0 done; 2 bad input (nothing written); 3 environment failure (cannot write, disk full, out of "
    "memory, results directory locked by another run); 4 `run` completed without a requirement (see the status in "
    "requirements.json); 70 internal error; 130/143 stopped by SIGINT/SIGTERM (results directory unchanged).";

struct CommandRegistrar {
  CommandRegistrar(int order, CommandSetup setup) { command_registry().push_back({order, setup}); }
};

}  // namespace seareq::app

#define SEAREQ_COMMAND_CAT2(a, b) a##b
#define SEAREQ_COMMAND_CAT(a, b) SEAREQ_COMMAND_CAT2(a, b)
#define SEAREQ_COMMAND(order, setup) \
  static const ::seareq::app::CommandRegistrar SEAREQ_COMMAND_CAT(seareq_command_, __LINE__)(order, setup)
