#include "base64.hpp"

namespace tendril::analyses {

void base64_append(std::string& out, const unsigned char* d, std::size_t n) {
  static const char* A = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  out.reserve(out.size() + 4 * ((n + 2) / 3));
  std::size_t i = 0;
  for (; i + 3 <= n; i += 3) {  // 3 bytes -> 4 characters of 6 bits
    unsigned v = (unsigned(d[i]) << 16) | (unsigned(d[i + 1]) << 8) | unsigned(d[i + 2]);
    out += A[(v >> 18) & 63];
    out += A[(v >> 12) & 63];
    out += A[(v >> 6) & 63];
    out += A[v & 63];
  }
  if (std::size_t rest = n - i) {
    unsigned v = unsigned(d[i]) << 16;
    if (rest == 2) v |= unsigned(d[i + 1]) << 8;
    out += A[(v >> 18) & 63];
    out += A[(v >> 12) & 63];
    out += rest == 2 ? A[(v >> 6) & 63] : '=';
    out += '=';
  }
}

}  // namespace tendril::analyses
