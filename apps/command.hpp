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

struct CommandRegistrar {
  CommandRegistrar(int order, CommandSetup setup) { command_registry().push_back({order, setup}); }
};

}  // namespace seareq::app

#define SEAREQ_COMMAND_CAT2(a, b) a##b
#define SEAREQ_COMMAND_CAT(a, b) SEAREQ_COMMAND_CAT2(a, b)
#define SEAREQ_COMMAND(order, setup) \
  static const ::seareq::app::CommandRegistrar SEAREQ_COMMAND_CAT(seareq_command_, __LINE__)(order, setup)
