#pragma once
// Base64 (RFC 4648, standard alphabet, '=' padding), as VTK's XML "binary" format uses it.
// A streaming encoder, so a header and the data after it form one base64 stream without
// first being copied into one buffer.
#include <cstddef>
#include <string>

namespace tendril::analyses {

class Base64Encoder {
 public:
  explicit Base64Encoder(std::string& out) : out_(out) {}
  void add(const void* data, std::size_t size);
  void finish();  // encodes the last 1-2 bytes with padding

 private:
  void emit(unsigned v, int chars);
  std::string& out_;
  unsigned char carry_[3] = {0, 0, 0};
  int carried_ = 0;
};

}  // namespace tendril::analyses
