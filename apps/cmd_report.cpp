// seareq report DIR: regenerates DIR/report.html from the result files in DIR.
#include <iostream>
#include <memory>

#include "command.hpp"
#include "seareq/report/report.hpp"

namespace seareq::app {
namespace {

void setup_report(CLI::App& root) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = root.add_subcommand("report", "Write DIR/report.html (tables and figures) from the result files in DIR");
  cmd->add_option("dir", *dir, "results directory written by `seareq run`")->required();
  cmd->callback([dir] {
    const std::filesystem::path written = report::write_report(*dir);
    std::cout << "report: " << written.string() << '\n';
  });
}

}  // namespace

SEAREQ_COMMAND(40, setup_report);

}  // namespace seareq::app
