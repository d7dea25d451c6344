#include "lag_record.hpp"

namespace tendril::hertz_coulomb {
namespace {

void append_sampling(const CapsuleSampling& s, std::vector<double>& out) { out.insert(out.end(), {double(s.pieces), s.beads}); }

CapsuleSampling read_sampling(const double* v) {
  CapsuleSampling s;
  s.pieces = int(v[0]);
  s.beads = v[1];
  return s;
}

}  // namespace

void append_lag(const PairLag& lag, std::vector<double>& out) {
  out.insert(out.end(), lag.weights.begin(), lag.weights.end());
  contact_law::append_lag(contact_law::PointLag{lag.friction, lag.touching}, out);  // the friction's part
  append_sampling(lag.sampling, out);
  append_sampling(lag.sampling_b, out);
  out.push_back(lag.line_stiffness);
}

PairLag read_lag(const double* v) {
  PairLag lag;
  for (int k = 0; k < max_pair_vertices; ++k) lag.weights[k] = v[k];
  v += max_pair_vertices;
  const contact_law::PointLag point = contact_law::read_lag(v);
  lag.friction = point.friction;
  lag.touching = point.touching;
  v += contact_law::lag_values;
  lag.sampling = read_sampling(v);
  lag.sampling_b = read_sampling(v + 2);
  lag.line_stiffness = v[4];
  return lag;
}

}  // namespace tendril::hertz_coulomb
