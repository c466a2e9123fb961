// seareq report DIR: regenerates DIR/report.html from the result files in DIR.
#include <iostream>
#include <filesystem>
#include <memory>
#include <optional>

#include "command.hpp"
#include "seareq/core/error.hpp"
#include "seareq/io/transaction.hpp"
#include "seareq/report/report.hpp"

namespace seareq::app {
namespace {

void setup_report(CLI::App& root) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = root.add_subcommand("report", "Write DIR/report.html (tables and figures) from the result files in DIR");
  cmd->add_option("dir", *dir, "results directory written by `seareq run`")->required();
  cmd->callback([dir] {
    // Not while a run replaces DIR (its report would be lost with the old directory). Without a lock file beside
    // DIR (a read-only parent) no run can be writing there.
    std::optional<io::DirLock> lock;
    try {
      if (std::filesystem::is_directory(*dir)) lock.emplace(*dir, "DIR");
    } catch (const InputError&) {
    }
    const std::filesystem::path written = report::write_report(*dir);
    std::cout << "report: " << written.string() << '\n';
  });
}

}  // namespace

SEAREQ_COMMAND(40, setup_report);

}  // namespace seareq::app
