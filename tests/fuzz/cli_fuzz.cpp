// libFuzzer target: the command line (every subcommand's CLI11 setup of apps/, without running a command).
// The input is split at NUL bytes into argv. A bad command line must end as CLI::Error (help, version and parse
// errors: main prints them, exit 0 or 2) or seareq::InputError (a bad value a parse-time check rejects: exit 2);
// anything else escaping, a crash or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "command.hpp"
#include "seareq/core/error.hpp"

namespace {
struct Parsed {};  // thrown once the command line is parsed and checked
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> words{"seareq"};
  std::string word;
  for (std::size_t k = 0; k < size && words.size() < 64; ++k) {
    if (data[k] == 0) {
      words.push_back(word);
      word.clear();
    } else {
      word.push_back(static_cast<char>(data[k]));
    }
  }
  words.push_back(word);
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);

  CLI::App root;
  seareq::app::setup_root(root);
  // Parse only: the commands' callbacks would run studies. The root's parse-complete callback runs after every
  // option's conversion and check, before any subcommand's callback, and stops there. (Replacing the commands'
  // callbacks instead would free the argument structs their lambdas own while the options still point into
  // them: a use-after-free of the harness, not of seareq.)
  root.parse_complete_callback([] { throw Parsed{}; });
  try {
    root.parse(static_cast<int>(words.size()), argv.data());
  } catch (const Parsed&) {
  } catch (const CLI::Error&) {
  } catch (const seareq::InputError&) {
  }
  return 0;
}
