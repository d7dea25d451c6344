#include "corotational.hpp"

#include <stdexcept>

namespace tendril::beam {
namespace {

using Row12 = Eigen::Matrix<double, 1, 12>;
using Mat3x12 = Eigen::Matrix<double, 3, 12>;

Mat3 frame_from(const Vec3& e1, const Vec3& p) {
  Vec3 e3 = e1.cross(p);
  const double n = e3.norm();
  if (!(n > 1e-12)) throw std::runtime_error("co-rotational beam: auxiliary vector parallel to the element axis");
  e3 /= n;
  Mat3 E;
  E.col(0) = e1;
  E.col(1) = e3.cross(e1);
  E.col(2) = e3;
  return E;
}

}  // namespace

Mat3 reference_element_frame(const Vec3& X1, const Vec3& X2, const Mat3& Q1, const Mat3& Q2) {
  const Vec3 e1 = (X2 - X1).normalized();
  return frame_from(e1, 0.5 * (Q1.col(1) + Q2.col(1)));
}

void evaluate_corotational(const Vec3& x1, const Vec3& x2, const Mat3& R1, const Mat3& R2,
                           const Mat3& C1, const Mat3& C2, const LocalBeam& local, double L,
                           bool want_gradient, bool want_tangent, CorotationalResult& out) {
  const Vec3 dx = x2 - x1;
  const double l = dx.norm();
  const Vec3 e1 = dx / l;
  const Mat3 P1 = R1 * C1, P2 = R2 * C2;  // nodal triads carried to the element axes
  const Vec3 p1 = P1.col(1), p2 = P2.col(1), p = 0.5 * (p1 + p2);
  const Mat3 E = frame_from(e1, p);
  const Vec3 e2 = E.col(1), e3 = E.col(2);
  out.frame = E;
  out.theta1 = rotation_log(E.transpose() * P1);
  out.theta2 = rotation_log(E.transpose() * P2);
  out.elongation = l - L;

  Vec7 d;
  d << out.elongation, out.theta1, out.theta2;
  const Vec7 f = local.K * d;
  local.energies(d, f, out.energy);
  if (!want_gradient && !want_tangent) return;

  // Spin of the element frame, omega = Omega dxi = e1 w1 dxi + e2 w2 dxi + e3 w3 dxi:
  //   omega.e2 = -e3.(a2 - a1)/l, omega.e3 = e2.(a2 - a1)/l,
  //   omega.e1 = [1/2 sum_i phi_i.(p_i x e3) - (p.e1) e3.(a2 - a1)/l] / (p.e2).
  const double s = p.dot(e2), c = p.dot(e1);
  Row12 w1 = Row12::Zero(), w2 = Row12::Zero(), w3 = Row12::Zero(), r = Row12::Zero();
  w1.segment<3>(0) = (c / (l * s)) * e3.transpose();
  w1.segment<3>(3) = (0.5 / s) * p1.cross(e3).transpose();
  w1.segment<3>(6) = -(c / (l * s)) * e3.transpose();
  w1.segment<3>(9) = (0.5 / s) * p2.cross(e3).transpose();
  w2.segment<3>(0) = e3.transpose() / l;
  w2.segment<3>(6) = -e3.transpose() / l;
  w3.segment<3>(0) = -e2.transpose() / l;
  w3.segment<3>(6) = e2.transpose() / l;
  r.segment<3>(0) = -e1.transpose();
  r.segment<3>(6) = e1.transpose();
  const Mat3x12 Omega = e1 * w1 + e2 * w2 + e3 * w3;

  // A_i = E^T (P_i - Omega): local spin of node i relative to the frame; B_i = T^{-1} A_i.
  Mat3x12 A1, A2;
  A1.row(0) = -w1; A1.row(1) = -w2; A1.row(2) = -w3;
  A2 = A1;
  A1.block<3, 3>(0, 3) += E.transpose();
  A2.block<3, 3>(0, 9) += E.transpose();
  const Mat3 Ti1 = tangent_inverse(out.theta1), Ti2 = tangent_inverse(out.theta2);
  Eigen::Matrix<double, 7, 12> B;
  B.row(0) = r;
  B.middleRows<3>(1) = Ti1 * A1;
  B.middleRows<3>(4) = Ti2 * A2;

  if (want_gradient) out.gradient = B.transpose() * f;
  if (!want_tangent) return;

  const double N = f(0);
  const Vec3 m1 = f.segment<3>(1), m2 = f.segment<3>(4);
  const Vec3 M1 = E * (Ti1.transpose() * m1), M2 = E * (Ti2.transpose() * m2);  // spatial moments
  const Vec3 V = M1 + M2;

  Mat12 K = B.transpose() * local.K * B;  // material part

  // Variation of r (the axial direction): N/l (I - e1 e1^T) in the position blocks.
  const Mat3 Pm = (Mat3::Identity() - e1 * e1.transpose()) * (N / l);
  K.block<3, 3>(0, 0) += Pm;
  K.block<3, 3>(6, 6) += Pm;
  K.block<3, 3>(0, 6) -= Pm;
  K.block<3, 3>(6, 0) -= Pm;

  // Variation of the spatial moments by the frame spin: d(E mu_i) = omega x M_i + ...
  // contributes sum_i (P_i - Omega)^T (-M_i^) Omega.
  {
    const Mat3x12 Y1 = skew(M1) * Omega, Y2 = skew(M2) * Omega;
    K.middleRows<3>(3) -= Y1;
    K.middleRows<3>(9) -= Y2;
    K += Omega.transpose() * (Y1 + Y2);
  }

  // Variation of T^{-T}(theta_i) at fixed local moment: A_i^T D_i B_i.
  K += A1.transpose() * (tangent_inverse_transpose_derivative(out.theta1, m1) * B.middleRows<3>(1));
  K += A2.transpose() * (tangent_inverse_transpose_derivative(out.theta2, m2) * B.middleRows<3>(4));

  // Variation of Omega^T itself: -sum_k [ w_k^T (e_k x V)^T Omega + (e_k.V) dw_k ].
  K -= w1.transpose() * (e1.cross(V).transpose() * Omega);
  K -= w2.transpose() * (e2.cross(V).transpose() * Omega);
  K -= w3.transpose() * (e3.cross(V).transpose() * Omega);
  {
    const Mat3x12 S3 = skew(e3) * Omega, S2 = skew(e2) * Omega;  // d e3 = -e3^ Omega dxi, ...
    // dw2 = [d e3, 0, -d e3, 0]/l - w2^T dl/l with d e3 = -(e3^) Omega, dl = r.
    Mat12 W2 = -w2.transpose() * r / l;
    W2.middleRows<3>(0) -= S3 / l;
    W2.middleRows<3>(6) += S3 / l;
    // dw3 = [-d e2, 0, d e2, 0]/l - w3^T dl/l with d e2 = -(e2^) Omega.
    Mat12 W3 = -w3.transpose() * r / l;
    W3.middleRows<3>(0) += S2 / l;
    W3.middleRows<3>(6) -= S2 / l;
    // dw1 = dv/s - w1^T ds/s for w1 = v/s.
    Row12 dc = (e1.cross(p)).transpose() * Omega, ds = (e2.cross(p)).transpose() * Omega;
    dc.segment<3>(3) += 0.5 * p1.cross(e1).transpose();
    dc.segment<3>(9) += 0.5 * p2.cross(e1).transpose();
    ds.segment<3>(3) += 0.5 * p1.cross(e2).transpose();
    ds.segment<3>(9) += 0.5 * p2.cross(e2).transpose();
    Mat12 dv = Mat12::Zero();
    const Mat3x12 da = (e3 * dc - c * S3) / l - (c / (l * l)) * e3 * r;
    dv.middleRows<3>(0) = da;
    dv.middleRows<3>(6) = -da;
    auto director_block = [&](const Vec3& pi, int col) {
      Mat3x12 blk = 0.5 * (pi.dot(e3) * Mat3::Identity() - e3 * pi.transpose()) * Omega;
      blk.block<3, 3>(0, col) += 0.5 * (pi * e3.transpose() - e3.dot(pi) * Mat3::Identity());
      return blk;
    };
    dv.middleRows<3>(3) = director_block(p1, 3);
    dv.middleRows<3>(9) = director_block(p2, 9);
    const Mat12 W1 = dv / s - w1.transpose() * ds / s;
    K -= e1.dot(V) * W1 + e2.dot(V) * W2 + e3.dot(V) * W3;
  }

  out.tangent = 0.5 * (K + K.transpose());
}

}  // namespace tendril::beam
