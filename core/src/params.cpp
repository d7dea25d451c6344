#include "tendril/params.hpp"

#include <cmath>
#include <sstream>

#include "tendril/format.hpp"

namespace tendril {

const char* to_string(ParamType t) {
  switch (t) {
    case ParamType::Real: return "real";
    case ParamType::Integer: return "integer";
    case ParamType::Boolean: return "boolean";
    case ParamType::String: return "string";
    case ParamType::RealList: return "list of reals";
    case ParamType::IntegerList: return "list of integers";
    case ParamType::RealTable: return "table of reals";
    case ParamType::TimeFunction: return "time function";
    case ParamType::StringList: return "list of strings";
  }
  return "?";
}

std::string ParamSpec::range_text() const {
  std::ostringstream o;
  if (!choices.empty()) {
    o << "one of: ";
    for (std::size_t i = 0; i < choices.size(); ++i) o << (i ? "|" : "") << choices[i];
    return o.str();
  }
  const bool lo = std::isfinite(lower), hi = std::isfinite(upper);
  if (lo && hi) {
    o << (lower_inclusive ? "[" : "(") << format_number(lower, 10) << ", " << format_number(upper, 10) << (upper_inclusive ? "]" : ")");
  } else if (lo) {
    o << (lower_inclusive ? ">= " : "> ") << format_number(lower, 10);
  } else if (hi) {
    o << (upper_inclusive ? "<= " : "< ") << format_number(upper, 10);
  }
  if (length >= 0) o << (lo || hi ? ", " : "") << "size " << length;
  return o.str();
}

ParamSpec& Schema::add(std::string name, ParamType type, std::string unit, std::string doc) {
  for (const auto& s : specs_)
    if (s.name == name) throw Error("schema declares parameter '" + name + "' twice");
  ParamSpec s;
  s.name = std::move(name);
  s.type = type;
  s.unit = std::move(unit);
  s.doc = std::move(doc);
  // Integers are stored as int64 but plugins (and the kernel) use them as int: the range is
  // that of int unless the spec narrows it, so no value is cut silently on the way.
  if (s.type == ParamType::Integer || s.type == ParamType::IntegerList) {
    s.lower = std::numeric_limits<int>::min();
    s.upper = std::numeric_limits<int>::max();
  }
  specs_.push_back(std::move(s));
  return specs_.back();
}

const ParamSpec* Schema::find(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

bool Schema::has_group(const std::string& prefix) const {
  const std::string p = prefix + ".";
  for (const auto& s : specs_)
    if (s.name.compare(0, p.size(), p) == 0) return true;
  return false;
}

void Params::set(const std::string& name, ParamValue v, SourceLocation where) {
  values_[name] = std::move(v);
  where_[name] = std::move(where);
}

bool Params::has(const std::string& name) const { return values_.count(name) > 0; }

const ParamValue& Params::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw Error("parameter '" + name + "' is not set (declared optional without default, or not in the schema)");
  return it->second;
}

template <class T>
static const T& as(const ParamValue& v, const std::string& name, const char* what) {
  if (auto p = std::get_if<T>(&v)) return *p;
  throw Error("parameter '" + name + "' is not a " + what);
}

double Params::real(const std::string& n) const {
  const auto& v = get(n);
  if (auto p = std::get_if<std::int64_t>(&v)) return double(*p);
  return as<double>(v, n, "real");
}
std::int64_t Params::integer(const std::string& n) const { return as<std::int64_t>(get(n), n, "integer"); }
bool Params::boolean(const std::string& n) const { return as<bool>(get(n), n, "boolean"); }
const std::string& Params::string(const std::string& n) const { return as<std::string>(get(n), n, "string"); }
const std::vector<double>& Params::reals(const std::string& n) const { return as<std::vector<double>>(get(n), n, "list of reals"); }
const std::vector<std::int64_t>& Params::integers(const std::string& n) const {
  return as<std::vector<std::int64_t>>(get(n), n, "list of integers");
}
const RealTable& Params::table(const std::string& n) const { return as<RealTable>(get(n), n, "table of reals"); }
TimeFunctionPtr Params::time_function(const std::string& n) const {
  const auto& v = get(n);
  if (auto p = std::get_if<double>(&v)) return make_constant(*p);
  return as<TimeFunctionPtr>(v, n, "time function");
}

const std::vector<std::string>& Params::strings(const std::string& n) const {
  return as<std::vector<std::string>>(get(n), n, "list of strings");
}

SourceLocation Params::where(const std::string& name) const {
  auto it = where_.find(name);
  if (it != where_.end()) return it->second;
  SourceLocation o = origin_;
  o.key = o.key.empty() ? name : o.key + "." + name;
  return o;
}

}  // namespace tendril
