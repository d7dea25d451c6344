#include "kirchhoff_love.hpp"

#include <cmath>

namespace tendril::loop_shell {
namespace {

Eigen::Matrix3d skew(const Vec3& a) {
  Eigen::Matrix3d S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

}  // namespace

Eigen::Matrix3d voigt_elasticity(double K, double nu, const Eigen::Vector3d& a_cov) {
  Eigen::Matrix2d A;
  A << a_cov(0), a_cov(2), a_cov(2), a_cov(1);
  const Eigen::Matrix2d c = A.inverse();  // contravariant metric
  auto C = [&](int a, int b, int g, int d) {
    return K * (nu * c(a, b) * c(g, d) + 0.5 * (1.0 - nu) * (c(a, g) * c(b, d) + c(a, d) * c(b, g)));
  };
  const int I[3][2] = {{0, 0}, {1, 1}, {0, 1}};
  Eigen::Matrix3d H;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) H(i, j) = C(I[i][0], I[i][1], I[j][0], I[j][1]);
  return H;
}

Eigen::Vector3d curvature(const SurfacePoint& p) {
  const Vec3 n = p.a1.cross(p.a2).normalized();
  return {p.a11.dot(n), p.a22.dot(n), p.a12.dot(n)};
}

Strains strains(const SurfacePoint& p, const ReferencePoint& ref) {
  const Eigen::Vector3d a(p.a1.dot(p.a1), p.a2.dot(p.a2), p.a1.dot(p.a2));
  return {0.5 * (a - ref.metric), ref.curvature - curvature(p)};
}

void add_full_hessian(const PointRows& p, Mat18& H) {
  H.middleRows<6>(3) += p.rows;
  for (int l : {0, 3, 4, 5}) H.block<3, 6>(3 * l, 3) += p.rows.middleCols<3>(3 * l).transpose();
  const Eigen::Matrix3d nn = p.normal * p.normal.transpose();
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l) H.block<3, 3>(9 + 3 * k, 9 + 3 * l) += p.normal_block(k, l) * nn;
}

void add_kirchhoff_love(const SurfacePoint& p, const ReferencePoint& ref, double thickness,
                        bool want_gradient, bool want_hessian, PointRows& out) {
  const double w = ref.weight;
  const double bend = thickness * thickness / 12.0;
  // Membrane, Voigt strains [alpha_11, alpha_22, 2 alpha_12].
  const Eigen::Vector3d em(0.5 * (p.a1.dot(p.a1) - ref.metric(0)),
                           0.5 * (p.a2.dot(p.a2) - ref.metric(1)),
                           p.a1.dot(p.a2) - ref.metric(2));
  const Eigen::Vector3d sm = ref.C * em;
  // Bending, Voigt strains [beta_11, beta_22, 2 beta_12].
  const Vec3 m = p.a1.cross(p.a2);
  const double j = m.norm();
  const Vec3 n = m / j;
  const Vec3 r[3] = {p.a11, p.a22, p.a12};
  const double twice[3] = {1.0, 1.0, 2.0};
  Eigen::Vector3d eb;
  for (int k = 0; k < 3; ++k) eb(k) = twice[k] * (ref.curvature(k) - r[k].dot(n));
  const Eigen::Vector3d sb = bend * (ref.C * eb);
  out.membrane += 0.5 * w * em.dot(sm);
  out.bending += 0.5 * w * eb.dot(sb);
  if (!want_gradient && !want_hessian) return;

  // Strain derivatives by z block (0 x, 1 a1, 2 a2, 3 a11, 4 a22, 5 a12); neither strain
  // depends on x, the membrane strains only on a1, a2 (Dm: columns of z 3..8).
  Eigen::Matrix<double, 3, 6> Dm = Eigen::Matrix<double, 3, 6>::Zero();
  Dm.block<1, 3>(0, 0) = p.a1.transpose();
  Dm.block<1, 3>(1, 3) = p.a2.transpose();
  Dm.block<1, 3>(2, 0) = p.a2.transpose();
  Dm.block<1, 3>(2, 3) = p.a1.transpose();
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - n * n.transpose();
  Eigen::Matrix<double, 3, 15> Db = Eigen::Matrix<double, 3, 15>::Zero();  // z columns 3..17
  Vec3 g[3];
  for (int k = 0; k < 3; ++k) {
    g[k] = P * r[k] / j;  // d(r . n)/dm
    // d b_k / d a1 = a2 x g_k, d b_k / d a2 = g_k x a1, d b_k / d r_k = n; e_b = -twice b.
    Db.block<1, 3>(k, 0) = -twice[k] * p.a2.cross(g[k]).transpose();
    Db.block<1, 3>(k, 3) = -twice[k] * g[k].cross(p.a1).transpose();
    Db.block<1, 3>(k, 6 + 3 * k) = -twice[k] * n.transpose();
  }
  out.gradient.segment<6>(3).noalias() += w * (Dm.transpose() * sm);
  out.gradient.segment<15>(3).noalias() += w * (Db.transpose() * sb);
  if (!want_hessian) return;

  HessianRows& H = out.rows;  // rows: a1 (0..2), a2 (3..5); columns: all of z
  // Material part Dm^T C Dm + bend Db^T C Db. Small fixed-size products: coefficient-based
  // (lazyProduct) beats Eigen's GEMM path here.
  const Eigen::Matrix<double, 3, 6> CDm = (w * ref.C).lazyProduct(Dm);
  const Eigen::Matrix<double, 3, 15> CDb = (w * bend * ref.C).lazyProduct(Db);
  H.block<6, 6>(0, 3).noalias() += Dm.transpose().lazyProduct(CDm);
  H.block<6, 15>(0, 3).noalias() += Db.leftCols<6>().transpose().lazyProduct(CDb);
  // Its r-r part: Db(k, r_l) = -twice_k n^T delta_kl.
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l) out.normal_block(k, l) += twice[k] * twice[l] * w * bend * ref.C(k, l);
  out.normal = n;
  // Second derivatives of the membrane strains, weighted by the membrane stresses.
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d H11 = w * sm(0) * I, H22 = w * sm(1) * I, H12 = w * sm(2) * I;
  // Second derivatives of b_k = r_k . n(a1 x a2), weighted by c_k = -twice_k sb_k w. They are
  // linear in r_k, so the weighted sum over k is the same expression in rho = sum_k c_k r_k.
  Vec3 rho = Vec3::Zero();
  double c[3];
  for (int k = 0; k < 3; ++k) {
    c[k] = -twice[k] * sb(k) * w;
    rho += c[k] * r[k];
  }
  const double rn = rho.dot(n);
  // Hessian of rho . m/|m| in m, and the derivative of P rho / |m| (= sum_k c_k g_k) folded in.
  const Eigen::Matrix3d Hm =
      (-(rho * n.transpose() + n * rho.transpose()) + 3.0 * rn * n * n.transpose() - rn * I) / (j * j);
  const Eigen::Matrix3d A1 = skew(p.a1), A2 = skew(p.a2);
  H11 -= A2 * Hm * A2;
  H22 -= A1 * Hm * A1;
  H12 += A2 * Hm * A1 - skew(P * rho / j);
  H.block<3, 3>(0, 3) += H11;
  H.block<3, 3>(3, 6) += H22;
  H.block<3, 3>(0, 6) += H12;
  H.block<3, 3>(3, 3) += H12.transpose();
  // Mixed a_k / r_k terms: d n / d a1 = -(P/j) [a2]x, d n / d a2 = (P/j) [a1]x.
  const Eigen::Matrix3d dn_da1_T = (-(P / j) * A2).transpose(), dn_da2_T = ((P / j) * A1).transpose();
  for (int k = 0; k < 3; ++k) {
    H.block<3, 3>(0, 9 + 3 * k) += c[k] * dn_da1_T;
    H.block<3, 3>(3, 9 + 3 * k) += c[k] * dn_da2_T;
  }
}

void add_kirchhoff_love(const SurfacePoint& p, const ReferencePoint& ref, double thickness,
                        bool want_gradient, bool want_hessian, PointEnergy& out) {
  PointRows pr;
  add_kirchhoff_love(p, ref, thickness, want_gradient, want_hessian, pr);
  out.membrane += pr.membrane;
  out.bending += pr.bending;
  if (want_gradient || want_hessian) out.gradient += pr.gradient;
  if (want_hessian) add_full_hessian(pr, out.hessian);
}

double add_pressure(const SurfacePoint& p, double pressure, double weight, bool want_gradient,
                    bool want_hessian, Vec18& g, HessianRows& rows) {
  const Vec3 m = p.a1.cross(p.a2);
  const double volume = weight * p.x.dot(m) / 3.0;
  const double c = -pressure * weight / 3.0;
  if (want_gradient) {
    g.segment<3>(0) += c * m;
    g.segment<3>(3) += c * p.a2.cross(p.x);
    g.segment<3>(6) += c * p.x.cross(p.a1);
  }
  if (want_hessian) {
    // x . (a1 x a2) is trilinear: d2/dx da1 = -[a2]x, d2/dx da2 = [a1]x, d2/da1 da2 = -[x]x
    // (rows x, columns a; the a_1, a_2 rows hold their transposes).
    const Eigen::Matrix3d X = c * skew(p.x);
    rows.block<3, 3>(0, 0) += c * skew(p.a2);   // (-c [a2]x)^T
    rows.block<3, 3>(3, 0) -= c * skew(p.a1);   // (c [a1]x)^T
    rows.block<3, 3>(0, 6) -= X;
    rows.block<3, 3>(3, 3) += X;                // (-c [x]x)^T
  }
  return volume;
}

double add_pressure(const SurfacePoint& p, double pressure, double weight, bool want_gradient,
                    bool want_hessian, Vec18& g, Mat18& H) {
  PointRows rows;
  const double volume = add_pressure(p, pressure, weight, want_gradient, want_hessian, g, rows.rows);
  if (want_hessian) add_full_hessian(rows, H);
  return volume;
}

}  // namespace tendril::loop_shell
