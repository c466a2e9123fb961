#pragma once
// Errors in three tiers: bad user input throws InputError and is reported once, in main, with exit status 2;
// a failure of the machine (a write that fails, a full disk, a directory locked by another run) throws
// EnvironmentError, exit status 3; numerical failure of a trial is a status value (see the stage headers),
// never an exception.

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

// The environment refused what a valid request needs: what() is one line naming the path and the reason.
class EnvironmentError : public std::runtime_error {
 public:
  explicit EnvironmentError(const std::string& message) : std::runtime_error(message) {}
};

// Formats a double the way messages and result files do: shortest round-trip representation.
std::string format_number(double value);

}  // namespace seareq
