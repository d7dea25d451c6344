#pragma once
// Base64 (RFC 4648, standard alphabet, '=' padding), as VTK's XML "binary" format uses it.
#include <cstddef>
#include <string>

namespace tendril::analyses {

void base64_append(std::string& out, const unsigned char* data, std::size_t size);

}  // namespace tendril::analyses
