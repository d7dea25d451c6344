#pragma once
// Internal: turning YAML nodes into checked Params against a Schema, with file:line:key errors.
#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

#include "tendril/error.hpp"
#include "tendril/params.hpp"

namespace tendril::detail {

// Collects every input problem of a scene, so the user sees them all at once.
class Problems {
 public:
  void add(InputError e) { errors_.push_back(std::move(e)); }
  void add(const SourceLocation& where, const std::string& what) { errors_.emplace_back(where, what); }
  bool empty() const { return errors_.empty(); }
  // Problems at `key` or below it came from somewhere else (a --set override): say so.
  void relocate(const std::string& key, const SourceLocation& to);
  // Throws one InputError whose message lists every problem, one per line.
  void throw_if_any() const;

 private:
  std::vector<InputError> errors_;
};

SourceLocation at(const std::string& file, const YAML::Node& node, const std::string& key);

// Validates map `node` against `schema`; keys in `reserved` belong to the caller and are
// skipped. `prefix` is the dotted path of `node` in the scene (for messages).
Params read_params(const YAML::Node& node, const Schema& schema, const std::set<std::string>& reserved,
                   const std::string& file, const std::string& prefix, const std::string& what, Problems& problems);

// Edit distance and the closest candidate within distance 2 ("" if none), for "did you mean".
std::size_t edit_distance(const std::string& a, const std::string& b);
std::string closest(const std::string& key, const std::vector<std::string>& candidates);

// Reports every key of map `n` not in `allowed` (with a "did you mean"); `what` names the map
// in messages ("a boundary condition").
void check_keys(const YAML::Node& n, const std::set<std::string>& allowed, const std::string& file, const std::string& key,
                const std::string& what, Problems& problems);

// A time function from a number or a {type: ...} map.
TimeFunctionPtr read_time_function(const YAML::Node& node, const std::string& file, const std::string& key, Problems& problems);

}  // namespace tendril::detail
