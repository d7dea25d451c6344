#include "base64.hpp"

namespace tendril::analyses {
namespace {
const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
}

// 3 bytes (24 bits, in v) -> `chars` characters of 6 bits each, padded with '=' to 4.
void Base64Encoder::emit(unsigned v, int chars) {
  char c[4] = {kAlphabet[(v >> 18) & 63], kAlphabet[(v >> 12) & 63], kAlphabet[(v >> 6) & 63], kAlphabet[v & 63]};
  for (int i = chars; i < 4; ++i) c[i] = '=';
  out_.append(c, 4);
}

void Base64Encoder::add(const void* data, std::size_t n) {
  const auto* d = static_cast<const unsigned char*>(data);
  std::size_t i = 0;
  while (carried_ > 0 && carried_ < 3 && i < n) carry_[carried_++] = d[i++];
  if (carried_ == 3) {
    emit((unsigned(carry_[0]) << 16) | (unsigned(carry_[1]) << 8) | unsigned(carry_[2]), 4);
    carried_ = 0;
  }
  if (carried_ == 0) {
    for (; i + 3 <= n; i += 3) emit((unsigned(d[i]) << 16) | (unsigned(d[i + 1]) << 8) | unsigned(d[i + 2]), 4);
    while (i < n) carry_[carried_++] = d[i++];
  }
}

void Base64Encoder::finish() {
  if (carried_ == 0) return;
  unsigned v = unsigned(carry_[0]) << 16;
  if (carried_ == 2) v |= unsigned(carry_[1]) << 8;
  emit(v, carried_ + 1);
  carried_ = 0;
}

}  // namespace tendril::analyses
