#include "yaml_params.hpp"

#include <cmath>

#include "tendril/format.hpp"

namespace tendril::detail {

void Problems::relocate(const std::string& key, const SourceLocation& to) {
  for (auto& e : errors_) {
    const std::string& k = e.where().key;
    if (k == key || k.compare(0, key.size() + 1, key + ".") == 0) {
      SourceLocation w = to;
      w.key = k;
      e = InputError(w, e.reason());
    }
  }
}

void Problems::throw_if_any() const {
  if (errors_.empty()) return;
  std::string rest;
  for (std::size_t i = 1; i < errors_.size(); ++i) rest += "\n" + errors_[i].where().str() + ": " + errors_[i].reason();
  if (errors_.size() > 1) rest += "\n(" + std::to_string(errors_.size()) + " problems)";
  throw InputError(errors_[0].where(), errors_[0].reason() + rest);
}

SourceLocation at(const std::string& file, const YAML::Node& node, const std::string& key) {
  SourceLocation l;
  l.file = file;
  l.key = key;
  if (node.IsDefined() && node.Mark().line >= 0) l.line = node.Mark().line + 1;
  return l;
}

namespace {

std::string join(const std::string& prefix, const std::string& key) { return prefix.empty() ? key : prefix + "." + key; }

bool read_double(const YAML::Node& n, double& out) {
  if (!n.IsScalar()) return false;
  try {
    out = n.as<double>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

bool read_int(const YAML::Node& n, std::int64_t& out) {
  if (!n.IsScalar()) return false;
  try {
    out = n.as<long long>();
    return true;
  } catch (const YAML::Exception&) {
  }
  double d;
  if (read_double(n, d) && std::isfinite(d) && d == std::floor(d) && std::fabs(d) < 9e15) {
    out = std::int64_t(d);
    return true;
  }
  return false;
}

std::string number_text(double v) { return format_number(v, 10); }

bool in_range(const ParamSpec& s, double v) {
  if (s.lower_inclusive ? v < s.lower : v <= s.lower) return false;
  if (s.upper_inclusive ? v > s.upper : v >= s.upper) return false;
  return true;
}

std::string describe(const ParamSpec& s) {
  std::string d = "'" + s.name + "' (" + to_string(s.type);
  if (!s.unit.empty() && s.unit != "-") d += ", " + s.unit;
  d += ")";
  if (!s.doc.empty()) d += ": " + s.doc;
  return d;
}

}  // namespace

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> d(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t prev = d[0];
    d[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cur = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
      prev = cur;
    }
  }
  return d[b.size()];
}

std::string closest(const std::string& key, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t bd = 3;
  for (const auto& c : candidates) {
    const auto d = edit_distance(key, c);
    if (d < bd) { bd = d; best = c; }
  }
  return best;
}

void check_keys(const YAML::Node& n, const std::set<std::string>& allowed, const std::string& file, const std::string& key,
                const std::string& what, Problems& problems) {
  if (!n.IsMap()) {
    problems.add(at(file, n, key), "expected a map for " + what);
    return;
  }
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.as<std::string>();
    if (!allowed.count(k)) {
      std::string known;
      for (const auto& a : allowed) known += (known.empty() ? "" : ", ") + a;
      std::string msg = "unknown key '" + k + "' for " + what;
      const std::string close = closest(k, std::vector<std::string>(allowed.begin(), allowed.end()));
      if (!close.empty()) msg += " (did you mean '" + close + "'?)";
      problems.add(at(file, it->first, key.empty() ? k : key + "." + k), msg + "; known keys: " + known);
    }
  }
}

namespace {

// Closest known key by edit distance, for "did you mean".
std::string suggestion(const std::string& key, const Schema& schema, const std::string& prefix) {
  std::string best;
  std::size_t bd = 3;
  for (const auto& s : schema.specs()) {
    std::string local = s.name;
    if (!prefix.empty()) {
      if (local.compare(0, prefix.size() + 1, prefix + ".") != 0) continue;
      local = local.substr(prefix.size() + 1);
    }
    local = local.substr(0, local.find('.'));
    const auto d = edit_distance(key, local);
    if (d < bd) { bd = d; best = local; }
  }
  return best;
}

std::string known_keys(const Schema& schema, const std::string& prefix) {
  std::set<std::string> keys;
  for (const auto& s : schema.specs()) {
    std::string local = s.name;
    if (!prefix.empty()) {
      if (local.compare(0, prefix.size() + 1, prefix + ".") != 0) continue;
      local = local.substr(prefix.size() + 1);
    }
    keys.insert(local.substr(0, local.find('.')));
  }
  std::string r;
  for (const auto& k : keys) r += (r.empty() ? "" : ", ") + k;
  return r.empty() ? "none" : r;
}

// Checks one value against its spec; on success stores it in `out`.
void read_value(const YAML::Node& n, const ParamSpec& s, const std::string& file, const std::string& key, Params& out,
                Problems& problems) {
  const SourceLocation where = at(file, n, key);
  auto bad = [&](const std::string& why) { problems.add(where, why); };
  auto check_number = [&](double v, const std::string& what) {
    if (!std::isfinite(v)) { bad(what + " must be a finite number, got " + number_text(v)); return false; }
    if (!in_range(s, v)) { bad(what + " = " + number_text(v) + " is out of range: must be " + s.range_text()); return false; }
    return true;
  };
  switch (s.type) {
    case ParamType::Real: {
      double v;
      if (!read_double(n, v)) return bad("expected a number (" + describe(s) + ")");
      if (check_number(v, "value")) out.set(s.name, v, where);
      return;
    }
    case ParamType::Integer: {
      std::int64_t v;
      if (!read_int(n, v)) return bad("expected an integer (" + describe(s) + ")");
      if (check_number(double(v), "value")) out.set(s.name, v, where);
      return;
    }
    case ParamType::Boolean: {
      bool v;
      try {
        if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "");
        v = n.as<bool>();
      } catch (const YAML::Exception&) {
        return bad("expected true or false (" + describe(s) + ")");
      }
      out.set(s.name, v, where);
      return;
    }
    case ParamType::String: {
      if (!n.IsScalar()) return bad("expected a string (" + describe(s) + ")");
      const std::string v = n.as<std::string>();
      if (!s.choices.empty() && std::find(s.choices.begin(), s.choices.end(), v) == s.choices.end())
        return bad("'" + v + "' is not allowed: must be " + s.range_text());
      out.set(s.name, v, where);
      return;
    }
    case ParamType::RealList:
    case ParamType::IntegerList: {
      if (!n.IsSequence()) return bad("expected a list (" + describe(s) + ")");
      if (s.length >= 0 && int(n.size()) != s.length)
        return bad("expected a list of " + std::to_string(s.length) + " values, got " + std::to_string(n.size()));
      std::vector<double> r;
      std::vector<std::int64_t> ri;
      for (std::size_t i = 0; i < n.size(); ++i) {
        const std::string what = "entry " + std::to_string(i);
        if (s.type == ParamType::RealList) {
          double v;
          if (!read_double(n[i], v)) return problems.add(at(file, n[i], key), what + ": expected a number");
          if (!check_number(v, what)) return;
          r.push_back(v);
        } else {
          std::int64_t v;
          if (!read_int(n[i], v)) return problems.add(at(file, n[i], key), what + ": expected an integer");
          if (!check_number(double(v), what)) return;
          ri.push_back(v);
        }
      }
      if (s.type == ParamType::RealList) out.set(s.name, r, where);
      else out.set(s.name, ri, where);
      return;
    }
    case ParamType::RealTable: {
      if (!n.IsSequence()) return bad("expected a list of lists (" + describe(s) + ")");
      RealTable t;
      for (std::size_t i = 0; i < n.size(); ++i) {
        const YAML::Node row = n[i];
        if (!row.IsSequence()) return problems.add(at(file, row, key), "row " + std::to_string(i) + ": expected a list");
        if (s.length >= 0 && int(row.size()) != s.length)
          return problems.add(at(file, row, key), "row " + std::to_string(i) + ": expected " + std::to_string(s.length) +
                                                      " values, got " + std::to_string(row.size()));
        std::vector<double> rv;
        for (std::size_t j = 0; j < row.size(); ++j) {
          double v;
          if (!read_double(row[j], v)) return problems.add(at(file, row[j], key), "expected a number");
          if (!check_number(v, "row " + std::to_string(i) + " entry " + std::to_string(j))) return;
          rv.push_back(v);
        }
        t.push_back(std::move(rv));
      }
      out.set(s.name, t, where);
      return;
    }
    case ParamType::StringList: {
      if (!n.IsSequence()) return bad("expected a list of strings (" + describe(s) + ")");
      std::vector<std::string> v;
      for (std::size_t i = 0; i < n.size(); ++i) {
        const std::string what = "entry " + std::to_string(i);
        if (!n[i].IsScalar()) return problems.add(at(file, n[i], key), what + ": expected a string");
        const std::string e = n[i].as<std::string>();
        if (!s.choices.empty() && std::find(s.choices.begin(), s.choices.end(), e) == s.choices.end())
          return problems.add(at(file, n[i], key), what + ": '" + e + "' is not allowed: must be " + s.range_text());
        if (std::find(v.begin(), v.end(), e) != v.end())
          return problems.add(at(file, n[i], key), what + ": '" + e + "' is listed twice");
        v.push_back(e);
      }
      out.set(s.name, v, where);
      return;
    }
    case ParamType::TimeFunction: {
      auto f = read_time_function(n, file, key, problems);
      if (!f) return;
      // Range check at t = 0 only: a time function's later values are the user's business.
      if (!in_range(s, f->value(0.0)))
        return bad("initial value " + number_text(f->value(0.0)) + " is out of range: must be " + s.range_text());
      out.set(s.name, f, where);
      return;
    }
  }
}

void walk(const YAML::Node& node, const Schema& schema, const std::set<std::string>& reserved, const std::string& file,
          const std::string& scene_prefix, const std::string& param_prefix, const std::string& what, Params& out,
          Problems& problems, std::set<std::string>& seen) {
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    if (param_prefix.empty() && reserved.count(key)) continue;
    const std::string pname = join(param_prefix, key);
    const std::string skey = join(scene_prefix, key);
    const YAML::Node value = it->second;
    const ParamSpec* spec = schema.find(pname);
    if (spec && value.IsMap() && schema.has_group(pname)) spec = nullptr;  // a key that is a value or a map of keys
    if (spec) {
      seen.insert(pname);  // present, even if invalid: not also "missing"
      read_value(value, *spec, file, skey, out, problems);
    } else if (schema.has_group(pname)) {
      if (!value.IsMap()) {
        problems.add(at(file, value, skey), "expected a map of keys (" + known_keys(schema, pname) + ")");
      } else {
        walk(value, schema, reserved, file, skey, pname, what, out, problems, seen);
      }
    } else {
      std::string msg = "unknown key '" + key + "' for " + what;
      const std::string s = suggestion(key, schema, param_prefix);
      if (!s.empty()) msg += " (did you mean '" + s + "'?)";
      msg += "; known keys here: " + known_keys(schema, param_prefix);
      problems.add(at(file, it->first, skey), msg);
    }
  }
}

}  // namespace

Params read_params(const YAML::Node& node, const Schema& schema, const std::set<std::string>& reserved,
                   const std::string& file, const std::string& prefix, const std::string& what, Problems& problems) {
  Params p;
  p.set_origin(at(file, node, prefix));
  if (!node.IsMap()) {
    problems.add(at(file, node, prefix), "expected a map of keys for " + what);
    return p;
  }
  std::set<std::string> seen;
  walk(node, schema, reserved, file, prefix, "", what, p, problems, seen);
  for (const auto& s : schema.specs()) {
    if (p.has(s.name) || seen.count(s.name)) continue;
    if (s.default_value) {
      p.set(s.name, *s.default_value, at(file, node, join(prefix, s.name)));
    } else if (s.is_required()) {
      problems.add(at(file, node, join(prefix, s.name)), "missing required key " + describe(s) + " for " + what);
    }
  }
  return p;
}

TimeFunctionPtr read_time_function(const YAML::Node& n, const std::string& file, const std::string& key, Problems& problems) {
  double c;
  if (n.IsScalar()) {
    if (!read_double(n, c) || !std::isfinite(c)) {
      problems.add(at(file, n, key), "expected a number or a time function map {type: constant|linear|ramp|exponential|table, ...}");
      return nullptr;
    }
    return make_constant(c);
  }
  if (!n.IsMap() || !n["type"]) {
    problems.add(at(file, n, key), "a time function is a number or a map with 'type' (constant, linear, ramp, exponential, table)");
    return nullptr;
  }
  const std::string type = n["type"].as<std::string>();
  Schema s;
  s.string("type", "kind of time function").required();
  if (type == "constant") {
    s.real("value", "", "the value").required();
  } else if (type == "linear") {
    s.real("value0", "", "value at t0").defaults(0.0);
    s.real("slope", "1/s", "rate of change").required();
    s.real("t0", "s", "reference time").defaults(0.0);
  } else if (type == "ramp") {
    s.real("t0", "s", "start of the ramp").defaults(0.0);
    s.real("t1", "s", "end of the ramp").required();
    s.real("value0", "", "value up to t0").defaults(0.0);
    s.real("value1", "", "value from t1 on").defaults(1.0);
  } else if (type == "exponential") {
    s.real("amplitude", "", "value at t0").defaults(1.0);
    s.real("rate", "1/s", "exponential rate (the paper's growth rate lambda)").required();
    s.real("t0", "s", "reference time").defaults(0.0);
    s.real("offset", "", "added constant: offset + amplitude exp(rate (t - t0))").defaults(0.0);
  } else if (type == "table") {
    s.add("points", ParamType::RealTable, "", "[[t, value], ...] with increasing t").size(2).required();
  } else {
    problems.add(at(file, n["type"], key + ".type"),
                 "unknown time function type '" + type + "' (known: constant, linear, ramp, exponential, table)");
    return nullptr;
  }
  Problems local;
  Params p = read_params(n, s, {}, file, key, "a '" + type + "' time function", local);
  if (!local.empty()) {
    try {
      local.throw_if_any();
    } catch (const InputError& e) {
      problems.add(e);
    }
    return nullptr;
  }
  try {
    if (type == "constant") return make_constant(p.real("value"));
    if (type == "linear") return make_linear(p.real("value0"), p.real("slope"), p.real("t0"));
    if (type == "ramp") return make_ramp(p.real("t0"), p.real("t1"), p.real("value0"), p.real("value1"));
    if (type == "exponential") return make_exponential(p.real("amplitude"), p.real("rate"), p.real("t0"), p.real("offset"));
    std::vector<std::pair<double, double>> pts;
    for (const auto& r : p.table("points")) pts.emplace_back(r[0], r[1]);
    return make_table(std::move(pts));
  } catch (const Error& e) {
    problems.add(at(file, n, key), e.what());
    return nullptr;
  }
}

}  // namespace tendril::detail
