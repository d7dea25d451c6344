#include "tendril/error.hpp"

namespace tendril {

std::string SourceLocation::str() const {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) s += ":" + std::to_string(line);
  if (!key.empty()) s += " (" + key + ")";
  return s;
}

InputError::InputError(SourceLocation where, const std::string& what)
    : Error(where.str() + ": " + what), where_(std::move(where)), reason_(what) {}

}  // namespace tendril
