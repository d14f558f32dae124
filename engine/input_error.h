#pragma once
// The one exception type for bad user input (files, keys, values, meshes).
//
// Its message always names where the problem is (file, line or key), the offending value and
// what was expected, so the CLI can print it as a single line and exit with code 2.
// Broken caller preconditions inside griplab throw std::invalid_argument instead; internal
// invariants use assert.

#include <stdexcept>
#include <string>

namespace griplab {

class InputError final : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace griplab
