#include "crossing_guard.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "distance_derivatives.hpp"
#include "point_triangle.hpp"
#include "segment_distance.hpp"

namespace tendril::hertz_coulomb {

ParallelMeasure parallel_measure(const Vec3& x0, const Vec3& x1, const Vec3& x2, const Vec3& x3) {
  // In z = (ea, eb): g = C^2 / (A B), A = ea.ea, B = eb.eb, C = ea.eb, s = 1 - g; products and
  // quotients of polynomials, differentiated as u v with u = C^2, v = 1 / w, w = A B.
  using V6 = Eigen::Matrix<double, 6, 1>;
  using M6 = Eigen::Matrix<double, 6, 6>;
  const Vec3 ea = x1 - x0, eb = x3 - x2;
  const double A = ea.squaredNorm(), B = eb.squaredNorm(), C = ea.dot(eb);
  V6 dA = V6::Zero(), dB = V6::Zero(), dC;
  dA.head<3>() = 2 * ea;
  dB.tail<3>() = 2 * eb;
  dC << eb, ea;
  M6 HA = M6::Zero(), HB = M6::Zero(), HC = M6::Zero();
  HA.topLeftCorner<3, 3>() = 2 * Eigen::Matrix3d::Identity();
  HB.bottomRightCorner<3, 3>() = 2 * Eigen::Matrix3d::Identity();
  HC.topRightCorner<3, 3>() = Eigen::Matrix3d::Identity();
  HC.bottomLeftCorner<3, 3>() = Eigen::Matrix3d::Identity();
  const double u = C * C, w = A * B, v = 1 / w;
  const V6 du = 2 * C * dC, dw = B * dA + A * dB;
  const M6 Hu = 2 * dC * dC.transpose() + 2 * C * HC;
  const M6 Hw = B * HA + A * HB + dA * dB.transpose() + dB * dA.transpose();
  const V6 dv = -dw / (w * w);
  const M6 Hv = 2 * dw * dw.transpose() / (w * w * w) - Hw / (w * w);
  const V6 dg = v * du + u * dv;
  const M6 Hg = v * Hu + u * Hv + du * dv.transpose() + dv * du.transpose();
  // z = P x: ea = x1 - x0, eb = x3 - x2.
  Eigen::Matrix<double, 6, 12> P = Eigen::Matrix<double, 6, 12>::Zero();
  P.block<3, 3>(0, 0) = -Eigen::Matrix3d::Identity();
  P.block<3, 3>(0, 3) = Eigen::Matrix3d::Identity();
  P.block<3, 3>(3, 6) = -Eigen::Matrix3d::Identity();
  P.block<3, 3>(3, 9) = Eigen::Matrix3d::Identity();
  ParallelMeasure m;
  m.s = std::max(0.0, 1 - u * v);
  m.gradient = -P.transpose() * dg;
  m.hessian = -P.transpose() * Hg * P;
  return m;
}

namespace {

// One term's energy E = m b(d) into the result, with its derivatives scattered from the
// term's local vertices (indices into the pair's six) to the pair's.
struct Accumulator {
  const DeepBarrier& guard;
  double k, offset;
  const Vec3* x;
  GuardResult& out;

  template <int N>
  void add(const ClosestPair& p, const std::array<int, N>& index, const ParallelMeasure* mollify) {
    const double d = p.distance;
    if (!(d > 0 && d < guard.reach)) return;
    const HertzResponse b = deep_barrier(guard, k, offset, offset - d);
    if (!(b.energy > 0 || b.force > 0)) return;
    double m = 1, dm = 0, d2m = 0;  // mollifier and its derivatives in s
    if (mollify && mollify->s < guard_parallel_band) {
      const double t = mollify->s / guard_parallel_band;
      m = t * (2 - t), dm = (2 - 2 * t) / guard_parallel_band, d2m = -2 / (guard_parallel_band * guard_parallel_band);
      if (m <= 0) return;
    }
    std::array<Vec3, N> local;
    for (int i = 0; i < N; ++i) local[std::size_t(i)] = x[index[std::size_t(i)]];
    const DistanceDerivatives dd = distance_derivatives(p, local.data());
    // -dE/dx = m F grad d - m' E grad s; d2E/dx2 = m (K grad d grad d^T - F H_d)
    //   - m' F (grad s grad d^T + grad d grad s^T) + m'' E grad s grad s^T + m' E H_s.
    Eigen::VectorXd f = m * b.force * dd.gradient;
    Eigen::MatrixXd K = m * (b.stiffness * dd.gradient * dd.gradient.transpose() - b.force * dd.hessian);
    if (mollify && dm != 0) {
      const Eigen::VectorXd gs = mollify->gradient;
      f -= dm * b.energy * gs;
      K += -dm * b.force * (gs * dd.gradient.transpose() + dd.gradient * gs.transpose()) +
           d2m * b.energy * gs * gs.transpose() + dm * b.energy * mollify->hessian;
    }
    for (int i = 0; i < N; ++i) {
      const int I = 3 * index[std::size_t(i)];
      out.force.segment<3>(I) += f.segment<3>(3 * i);
      for (int j = 0; j < N; ++j) out.stiffness.block<3, 3>(I, 3 * index[std::size_t(j)]) += K.block<3, 3>(3 * i, 3 * j);
    }
    out.active = true;
    out.energy += m * b.energy;
    out.normal_force += m * b.force;
    out.deepest = std::max(out.deepest, offset - d);
  }
};

}  // namespace

GuardResult crossing_guard(const DeepBarrier& guard, double k, double offset, const Vec3* x) {
  GuardResult r;
  r.force = Eigen::VectorXd::Zero(18);
  r.stiffness = Eigen::MatrixXd::Zero(18, 18);
  r.deepest = -INFINITY;
  if (!(guard.reach > 0)) return r;
  Accumulator acc{guard, k, offset, x, r};
  for (int i = 0; i < 3; ++i) {
    acc.add<4>(point_triangle(x[i], x[3], x[4], x[5]), {i, 3, 4, 5}, nullptr);
    acc.add<4>(point_triangle(x[3 + i], x[0], x[1], x[2]), {3 + i, 0, 1, 2}, nullptr);
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int a0 = i, a1 = (i + 1) % 3, b0 = 3 + j, b1 = 3 + (j + 1) % 3;
      const ClosestPair p = segment_segment(x[a0], x[a1], x[b0], x[b1]);
      if (!(p.distance < guard.reach)) continue;
      const ParallelMeasure m = parallel_measure(x[a0], x[a1], x[b0], x[b1]);
      acc.add<4>(p, {a0, a1, b0, b1}, &m);
    }
  return r;
}

}  // namespace tendril::hertz_coulomb
