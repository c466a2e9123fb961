#include "seareq/core/error.hpp"

#include <charconv>
#include <array>

namespace seareq {

InputError::InputError(std::string key, std::string value, std::string allowed)
    : std::runtime_error(key + ": " + value + " is not allowed; expected " + allowed), key_(std::move(key)) {}

InputError::InputError(const std::string& message) : std::runtime_error(message) {}

std::string format_number(double value) {
  std::array<char, 32> buffer{};
  auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return ec == std::errc{} ? std::string(buffer.data(), end) : std::string("?");
}

}  // namespace seareq
