#pragma once
// Typed, documented parameters. Every plugin type declares a Schema; the scene loader checks
// every value against it (type, range, choices, required) before anything runs, and hands the
// plugin a Params object holding exactly the declared keys (defaults filled in).
// Nested YAML maps are addressed with dotted names: "material.E" is `material: {E: ...}`.
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "tendril/error.hpp"
#include "tendril/time_function.hpp"

namespace tendril {

enum class ParamType {
  Real,          // double
  Integer,       // int64
  Boolean,
  String,        // optionally restricted to `choices`
  RealList,      // [a, b, c]
  IntegerList,   // [0, 3, 5]
  RealTable,     // [[a, b], [c, d]]  (rows may differ in length unless `columns` is set)
  TimeFunction,  // a number or a {type: ...} map, see time_function.hpp
  StringList,    // [a, b]: each entry one of `choices` when set, no entry twice
};
const char* to_string(ParamType t);

using RealTable = std::vector<std::vector<double>>;
using ParamValue = std::variant<double, std::int64_t, bool, std::string, std::vector<double>,
                                std::vector<std::int64_t>, RealTable, TimeFunctionPtr, std::vector<std::string>>;

struct ParamSpec {
  std::string name;  // dotted path, e.g. "material.E"
  ParamType type = ParamType::Real;
  std::string unit;  // SI unit, "-" for dimensionless, "" where meaningless
  std::string doc;   // one line
  std::optional<ParamValue> default_value;  // none and !optional_ => required
  bool optional_ = false;                   // may be absent with no default
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool lower_inclusive = true, upper_inclusive = true;
  std::vector<std::string> choices;  // String and StringList (per entry)
  int length = -1;                   // RealList/IntegerList: required length; RealTable: columns

  // Fluent helpers used when declaring schemas.
  ParamSpec& required() { default_value.reset(); optional_ = false; return *this; }
  ParamSpec& optional() { optional_ = true; return *this; }
  ParamSpec& defaults(ParamValue v) { default_value = std::move(v); return *this; }
  ParamSpec& positive() { lower = 0; lower_inclusive = false; return *this; }
  ParamSpec& non_negative() { lower = 0; lower_inclusive = true; return *this; }
  ParamSpec& at_least(double v) { lower = v; lower_inclusive = true; return *this; }
  ParamSpec& greater_than(double v) { lower = v; lower_inclusive = false; return *this; }
  ParamSpec& at_most(double v) { upper = v; upper_inclusive = true; return *this; }
  ParamSpec& less_than(double v) { upper = v; upper_inclusive = false; return *this; }
  ParamSpec& one_of(std::vector<std::string> c) { choices = std::move(c); return *this; }
  ParamSpec& size(int n) { length = n; return *this; }

  bool is_required() const { return !default_value && !optional_; }
  std::string range_text() const;  // "> 0", "[0, 0.5)", "one of: a|b", "" when unrestricted
};

class Schema {
 public:
  ParamSpec& add(std::string name, ParamType type, std::string unit, std::string doc);
  ParamSpec& real(std::string name, std::string unit, std::string doc) {
    return add(std::move(name), ParamType::Real, std::move(unit), std::move(doc));
  }
  ParamSpec& integer(std::string name, std::string doc) {
    return add(std::move(name), ParamType::Integer, "-", std::move(doc));
  }
  ParamSpec& boolean(std::string name, std::string doc) {
    return add(std::move(name), ParamType::Boolean, "", std::move(doc));
  }
  ParamSpec& string(std::string name, std::string doc) {
    return add(std::move(name), ParamType::String, "", std::move(doc));
  }
  ParamSpec& time_function(std::string name, std::string unit, std::string doc) {
    return add(std::move(name), ParamType::TimeFunction, std::move(unit), std::move(doc));
  }
  const std::vector<ParamSpec>& specs() const { return specs_; }
  const ParamSpec* find(const std::string& name) const;
  // True if some spec name starts with `prefix + "."` (so `prefix` is a nested map).
  bool has_group(const std::string& prefix) const;

 private:
  std::vector<ParamSpec> specs_;
};

// Checked parameter values of one plugin object. Accessors throw Error on a name the schema
// does not declare or on a type mismatch (programming errors, not user errors).
class Params {
 public:
  void set(const std::string& name, ParamValue v, SourceLocation where = {});
  bool has(const std::string& name) const;  // false for optional keys the scene left out

  double real(const std::string& name) const;
  std::int64_t integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  const std::string& string(const std::string& name) const;
  const std::vector<double>& reals(const std::string& name) const;
  const std::vector<std::int64_t>& integers(const std::string& name) const;
  const RealTable& table(const std::string& name) const;
  TimeFunctionPtr time_function(const std::string& name) const;
  const std::vector<std::string>& strings(const std::string& name) const;

  // Where the value came from, for errors a plugin raises after its own cross-checks.
  SourceLocation where(const std::string& name) const;
  // Location of the whole object (the map that held these keys).
  const SourceLocation& origin() const { return origin_; }
  void set_origin(SourceLocation o) { origin_ = std::move(o); }
  const std::map<std::string, ParamValue>& values() const { return values_; }

 private:
  const ParamValue& get(const std::string& name) const;
  std::map<std::string, ParamValue> values_;
  std::map<std::string, SourceLocation> where_;
  SourceLocation origin_;
};

}  // namespace tendril
