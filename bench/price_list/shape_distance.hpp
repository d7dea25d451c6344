#pragma once
// Distance between two closed centrelines of different resolution: the reference polyline is
// resampled at the arclength fractions (from node 0, along the current centreline) of the
// other ring's nodes, the reference samples are moved by the best rigid motion (rotation and
// translation, no reflection: Kabsch 1976, by the SVD of the 3x3 covariance), and the RMS of
// the remaining node distances is returned. Node 0 is the same material point in both rings
// (the meshes share their start, and growth is uniform).
#include <cmath>
#include <vector>

#include <Eigen/Dense>

namespace tendril::price_list {

// Arclength fractions s_i / L of the nodes of the closed ring of n nodes (x: 3 per node).
inline std::vector<double> arclength_fractions(const std::vector<double>& x, int n, double* length = nullptr) {
  std::vector<double> s(n + 1, 0.0);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    s[i + 1] = s[i] + std::hypot(x[3 * j] - x[3 * i], x[3 * j + 1] - x[3 * i + 1], x[3 * j + 2] - x[3 * i + 2]);
  }
  if (length) *length = s[n];
  for (double& v : s) v /= s[n];
  return s;  // n + 1 values, the last (1) is node 0 again
}

// The closed ring of n nodes, piecewise linear, at the arclength fractions f (in [0, 1]).
inline std::vector<double> resample(const std::vector<double>& x, int n, const std::vector<double>& f) {
  const std::vector<double> s = arclength_fractions(x, n);
  std::vector<double> out;
  out.reserve(3 * f.size());
  int k = 0;
  for (double t : f) {
    while (k + 1 < n && s[k + 1] < t) ++k;  // f ascending: one sweep
    const double w = s[k + 1] > s[k] ? (t - s[k]) / (s[k + 1] - s[k]) : 0.0;
    const int a = k, b = (k + 1) % n;
    for (int c = 0; c < 3; ++c) out.push_back((1 - w) * x[3 * a + c] + w * x[3 * b + c]);
  }
  return out;
}

// RMS distance of the n nodes of x to the reference ring (m nodes) after resampling and the
// best rigid alignment.
inline double aligned_rms_distance(const std::vector<double>& x, int n, const std::vector<double>& reference, int m) {
  std::vector<double> f = arclength_fractions(x, n);
  f.pop_back();
  const std::vector<double> y = resample(reference, m, f);
  using M = Eigen::Matrix<double, 3, Eigen::Dynamic>;
  const M P = Eigen::Map<const M>(x.data(), 3, n), Q = Eigen::Map<const M>(y.data(), 3, n);
  const Eigen::Vector3d cp = P.rowwise().mean(), cq = Q.rowwise().mean();
  const M Pc = P.colwise() - cp, Qc = Q.colwise() - cq;
  const Eigen::Matrix3d H = Qc * Pc.transpose();  // rotate Q onto P: R = V diag(1, 1, d) U^T
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  const Eigen::Matrix3d R = svd.matrixV() * D * svd.matrixU().transpose();
  const M diff = Pc - R * Qc;
  return std::sqrt(diff.colwise().squaredNorm().sum() / n);
}

}  // namespace tendril::price_list
