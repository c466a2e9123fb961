// The root of the command line, shared by main and the command-line fuzz target (tests/fuzz).
#include <algorithm>

#include "command.hpp"

namespace seareq::app {

std::vector<CommandEntry>& command_registry() {
  static std::vector<CommandEntry> registry;
  return registry;
}

void setup_root(CLI::App& root) {
  root.description("seareq: what a running leg's series-elastic actuators must be able to do");
  root.footer(kExitStatusHelp);
  root.set_version_flag("--version", SEAREQ_VERSION);
  root.require_subcommand(1);
  auto entries = command_registry();
  std::sort(entries.begin(), entries.end(), [](auto& a, auto& b) { return a.order < b.order; });
  for (const auto& entry : entries) entry.setup(root);
  // An empty value (`-o ''`, `--threads ''`) is an error, never the default or 0: on every option that takes one.
  const CLI::Validator non_empty(
      [](std::string& value) { return value.empty() ? std::string("an empty value is not allowed") : std::string(); },
      "NONEMPTY", "non-empty");
  for (CLI::App* command : root.get_subcommands({}))
    for (CLI::Option* option : command->get_options())
      if (option->get_items_expected_min() > 0) option->check(non_empty);
}

}  // namespace seareq::app
