// libFuzzer target: the config loader (io::load_config_text) on arbitrary bytes. A bad config must end as
// seareq::InputError (one message per problem); anything else that escapes — another exception, a crash, a
// sanitizer report, a hang past -timeout — is a finding. An accepted config must write back (to_toml) to a
// text that loads again and writes back to itself (config.toml reproduces the run): a failure of that is a
// finding too, reported by abort() with both texts.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "seareq/core/error.hpp"
#include "seareq/io/config.hpp"

namespace {

[[noreturn]] void finding(const char* what, std::string_view input, const std::string& written, const char* error) {
  std::fprintf(stderr, "config_fuzz: %s\n--- input\n%.*s\n--- written\n%s\n--- error\n%s\n", what,
               static_cast<int>(input.size()), input.data(), written.c_str(), error);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  seareq::study::StudyConfig config;
  try {
    config = seareq::io::load_config_text(text, "fuzz.toml");
  } catch (const seareq::InputError&) {
    return 0;  // rejected with a message: what a bad config must do
  }
  const std::string written = seareq::io::to_toml(config);
  try {
    const std::string again = seareq::io::to_toml(seareq::io::load_config_text(written, "written.toml"));
    if (again != written) finding("the written config does not write back to itself", text, written, again.c_str());
  } catch (const seareq::InputError& e) {
    finding("the written config of an accepted one is rejected", text, written, e.what());
  }
  return 0;
}
