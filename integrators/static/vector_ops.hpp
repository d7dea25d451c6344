#pragma once
// The few dense-vector operations the path-following code needs, on std::vector (the
// kernel's vector type for equations).
#include <cmath>
#include <vector>

namespace tendril::statics {

inline double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}
inline double norm(const std::vector<double>& a) { return std::sqrt(dot(a, a)); }
// y += s x
inline void axpy(double s, const std::vector<double>& x, std::vector<double>& y) {
  for (std::size_t i = 0; i < y.size(); ++i) y[i] += s * x[i];
}

}  // namespace tendril::statics
