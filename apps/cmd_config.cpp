// seareq config --defaults: the complete default config (the paper study) as TOML; every key is there, so it
// is a template to edit. seareq config FILE: loads and validates FILE and prints it fully resolved. Both end with
// the chain the config builds, as TOML comments (io/chain_text.hpp).
#include <iostream>

#include "command.hpp"
#include "seareq/core/error.hpp"
#include "seareq/io/chain_text.hpp"
#include "seareq/io/config.hpp"

namespace seareq::app {
namespace {

struct ConfigArgs {
  bool defaults = false;
  std::string file;
};

void setup_config(CLI::App& root) {
  auto args = std::make_shared<ConfigArgs>();
  CLI::App* cmd = root.add_subcommand("config", "Print the default config (--defaults) or check and resolve one");
  cmd->add_flag("--defaults", args->defaults, "print the complete default config (the paper study) as TOML");
  cmd->add_option("file", args->file, "a config file to validate and print fully resolved");
  cmd->callback([args] {
    if (args->defaults == !args->file.empty())
      throw InputError("config", args->file.empty() ? "(nothing)" : args->file, "either --defaults or one FILE");
    const study::StudyConfig config = args->defaults ? study::paper_study() : io::load_config_file(args->file);
    std::cout << io::to_toml(config) << '\n' << io::describe_chain(config.leg.chain);
  });
}

}  // namespace

SEAREQ_COMMAND(35, setup_config);

}  // namespace seareq::app
