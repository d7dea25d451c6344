#pragma once
// Minimal JSON output (RFC 8259): string escaping and numbers. Non-finite numbers have no
// JSON form and are written as null.
#include <string>

namespace tendril::analyses {

std::string json_string(const std::string& s);  // with the quotes
std::string json_number(double v);
std::string json_number(long long v);

}  // namespace tendril::analyses
