#pragma once
// Errors in three tiers (STYLE.md): bad user input throws InputError and is reported once, in main, with
// exit status 2; numerical failure of a trial is a status value (see the stage headers), never an exception.

#include <stdexcept>
#include <string>

namespace seareq {

// A user-supplied value that is not allowed. what() is one line: "<key>: <value> is not allowed; expected <allowed>".
class InputError : public std::runtime_error {
 public:
  InputError(std::string key, std::string value, std::string allowed);
  // For messages that already name key, value and what is allowed (e.g. the config validator's).
  explicit InputError(const std::string& message);

  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

// Formats a double the way messages and result files do: shortest round-trip representation.
std::string format_number(double value);

}  // namespace seareq
