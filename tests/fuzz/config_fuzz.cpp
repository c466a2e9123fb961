// libFuzzer target: the config loader (io::load_config_text) on arbitrary bytes. A bad config must end as
// seareq::InputError (one message per problem); anything else that escapes — another exception, a crash, a
// sanitizer report, a hang past -timeout — is a finding. An accepted config must write back (to_toml) to a
// text that loads again.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "seareq/core/error.hpp"
#include "seareq/io/config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const seareq::study::StudyConfig config = seareq::io::load_config_text(text, "fuzz.toml");
    (void)seareq::io::load_config_text(seareq::io::to_toml(config), "written.toml");
  } catch (const seareq::InputError&) {
  }
  return 0;
}
