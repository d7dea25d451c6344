#pragma once
#include <stdexcept>
#include <string>

namespace tendril {

// Where a value came from: "scene.yaml:12 (bodies.0.material.E)". Empty file means "not from a file".
struct SourceLocation {
  std::string file;
  int line = 0;  // 1-based; 0 = unknown
  std::string key;  // dotted path of the key, e.g. bodies.0.material.E
  std::string str() const;
};

// Any error tendril reports to a user.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input: the message names file, line and key. The CLI exits with status 2 on these.
class InputError : public Error {
 public:
  InputError(SourceLocation where, const std::string& what);
  const SourceLocation& where() const { return where_; }
  const std::string& reason() const { return reason_; }

 private:
  SourceLocation where_;
  std::string reason_;
};

// A plugin library that cannot be used (missing, wrong ABI, duplicate type name).
class PluginError : public Error {
 public:
  using Error::Error;
};

}  // namespace tendril
