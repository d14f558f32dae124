#pragma once
// One settable key as `griplab list keys` shows it: default, unit, valid values, meaning.

#include <string>

namespace griplab::experiments {

struct KeyInfo {
  std::string key;           ///< dotted, e.g. "object.mu"
  std::string default_text;  ///< as it would be written in an experiment file
  std::string unit;          ///< SI unit; "1" when dimensionless; empty for text and choices
  std::string range;         ///< valid values, as the checks enforce them
  std::string meaning;       ///< one line
};

}  // namespace griplab::experiments
