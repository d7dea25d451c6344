#pragma once
// Output helpers every observer uses: files are written to a temporary name and renamed, so
// a reader never sees a half-written file and a crash leaves the previous version intact.
#include <string>

namespace tendril {

// Writes `content` to `path` atomically (temp file in the same folder, fsync, rename).
void write_file_atomic(const std::string& path, const std::string& content);
// Creates a folder and its parents; throws Error with the path on failure.
void make_directories(const std::string& path);
// Formats a double with full round-trip precision (17 significant digits, shortest form).
std::string format_double(double v);

}  // namespace tendril
