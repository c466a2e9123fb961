// seareq: derives the dynamic requirements of the series-elastic actuators of a running leg.
#include <algorithm>
#include <iostream>
#include <sstream>
#include <string>

#include "command.hpp"
#include "seareq/core/error.hpp"

namespace seareq::app {
std::vector<CommandEntry>& command_registry() {
  static std::vector<CommandEntry> registry;
  return registry;
}
}  // namespace seareq::app

int main(int argc, char** argv) {
  using namespace seareq::app;
  CLI::App root{"seareq: what a running leg's series-elastic actuators must be able to do"};
  root.set_version_flag("--version", SEAREQ_VERSION);
  root.require_subcommand(1);
  auto entries = command_registry();
  std::sort(entries.begin(), entries.end(), [](auto& a, auto& b) { return a.order < b.order; });
  for (const auto& entry : entries) entry.setup(root);
  try {
    root.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return root.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "seareq: " << e.what() << '\n';
    return 2;
  } catch (const seareq::InputError& e) {
    // A config error lists every problem, one per line: each line gets the prefix.
    std::istringstream lines(e.what());
    for (std::string line; std::getline(lines, line);) std::cerr << "seareq: " << line << '\n';
    return 2;
  }
  return 0;
}
