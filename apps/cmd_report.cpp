// seareq report DIR [--actuator FILE]: regenerates DIR/report.html from the result files in DIR.
#include <iostream>
#include <filesystem>
#include <memory>
#include <optional>

#include "command.hpp"
#include "seareq/core/error.hpp"
#include "seareq/io/actuator_file.hpp"
#include "seareq/io/transaction.hpp"
#include "seareq/report/report.hpp"

namespace seareq::app {
namespace {

void setup_report(CLI::App& root) {
  auto dir = std::make_shared<std::string>();
  auto actuator_file = std::make_shared<std::string>();
  CLI::App* cmd = root.add_subcommand("report", "Write DIR/report.html (tables and figures) from the result files in DIR");
  cmd->add_option("dir", *dir, "results directory written by `seareq run`")->required();
  cmd->add_option("--actuator", *actuator_file,
                  "actuator file (as `seareq check` reads it): mark its (Ks, ωn) point on the lookup figure, with its "
                  "margin to the bound, and draw its torque-speed line on the torque-speed figure (default: the study "
                  "config's [actuator.*] when they set every value)");
  cmd->callback([dir, actuator_file] {
    std::optional<sim::ActuatorSet> actuator;
    if (!actuator_file->empty()) actuator = io::load_actuator_file(*actuator_file, "--actuator");  // read before anything is written
    // Not while a run replaces DIR (its report would be lost with the old directory). Without a lock file beside
    // DIR (a read-only parent) no run can be writing there.
    std::optional<io::DirLock> lock;
    try {
      if (std::filesystem::is_directory(*dir)) lock.emplace(*dir, "DIR");
    } catch (const InputError&) {
    }
    const std::filesystem::path written = report::write_report(*dir, {}, actuator, *actuator_file);
    std::cout << "report: " << written.string() << '\n';
  });
}

}  // namespace

SEAREQ_COMMAND(40, setup_report);

}  // namespace seareq::app
