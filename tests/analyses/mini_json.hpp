#pragma once
// A strict JSON (RFC 8259) reader for checking the summary file: rejects trailing commas,
// bare NaN/Infinity, unescaped control characters, and anything after the top value.
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace test_json {

struct Value {
  enum Type { Null, Bool, Number, String, Array, Object } type = Null;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<Value> array;
  std::map<std::string, Value> object;

  bool has(const std::string& k) const { return type == Object && object.count(k) > 0; }
  const Value& operator[](const std::string& k) const;  // throws if absent
};

Value parse(const std::string& text);  // throws std::runtime_error

}  // namespace test_json
