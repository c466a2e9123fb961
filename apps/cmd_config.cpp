// seareq config --defaults: the complete default config (the paper study) as TOML; every key is there, so it
// is a template to edit. seareq config FILE: loads and validates FILE and prints it fully resolved. Both end with
// the chain the config builds, as TOML comments (io/chain_text.hpp).
// seareq config --markdown: docs/config.md, every key with its unit, default, range and description.
#include <iostream>
#include <optional>

#include "command.hpp"
#include "seareq/core/error.hpp"
#include "seareq/io/chain_text.hpp"
#include "seareq/io/config.hpp"
#include "seareq/io/config_schema.hpp"

namespace seareq::app {
namespace {

struct ConfigArgs {
  bool defaults = false;
  bool markdown = false;
  std::string file;
};

void setup_config(CLI::App& root) {
  auto args = std::make_shared<ConfigArgs>();
  CLI::App* cmd = root.add_subcommand("config", "Print the default config (--defaults) or check and resolve one");
  cmd->add_flag("--defaults", args->defaults, "print the complete default config (the paper study) as TOML");
  cmd->add_flag("--markdown", args->markdown, "print the reference of every key (docs/config.md) as Markdown");
  cmd->add_option("file", args->file, "a config file to validate and print fully resolved");
  cmd->callback([args] {
    if (static_cast<int>(args->defaults) + static_cast<int>(args->markdown) + static_cast<int>(!args->file.empty()) != 1)
      throw InputError("config", args->file.empty() ? "(nothing)" : args->file,
                       "exactly one of --defaults, --markdown or one FILE");
    if (args->markdown) {
      std::cout << io::config_markdown();
      return;
    }
    const study::StudyConfig config = args->defaults ? study::paper_study() : io::load_config_file(args->file);
    // A URDF leg: read again for the joints and lumped links each segment came from (the loader has checked it).
    std::optional<io::UrdfLeg> urdf;
    if (!config.urdf.path.empty())
      urdf = io::import_urdf_leg(config.urdf.resolved_path, config.urdf.joints, config.urdf.tip);
    std::cout << io::to_toml(config) << '\n' << io::describe_chain(config.leg.chain, urdf ? &*urdf : nullptr);
  });
}

}  // namespace

SEAREQ_COMMAND(35, setup_config);

}  // namespace seareq::app
