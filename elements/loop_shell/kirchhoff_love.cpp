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

void add_kirchhoff_love(const SurfacePoint& p, const ReferencePoint& ref, double thickness,
                        bool want_gradient, bool want_hessian, PointEnergy& out) {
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

  // z blocks: 0 x, 1 a1, 2 a2, 3 a11, 4 a22, 5 a12.
  Eigen::Matrix<double, 3, 18> Dm = Eigen::Matrix<double, 3, 18>::Zero();
  Dm.block<1, 3>(0, 3) = p.a1.transpose();
  Dm.block<1, 3>(1, 6) = p.a2.transpose();
  Dm.block<1, 3>(2, 3) = p.a2.transpose();
  Dm.block<1, 3>(2, 6) = p.a1.transpose();
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - n * n.transpose();
  Eigen::Matrix<double, 3, 18> Db = Eigen::Matrix<double, 3, 18>::Zero();
  Vec3 g[3];
  for (int k = 0; k < 3; ++k) {
    g[k] = P * r[k] / j;  // d(r . n)/dm
    // d b_k / d a1 = a2 x g_k, d b_k / d a2 = g_k x a1, d b_k / d r_k = n; e_b = -twice b.
    Db.block<1, 3>(k, 3) = -twice[k] * p.a2.cross(g[k]).transpose();
    Db.block<1, 3>(k, 6) = -twice[k] * g[k].cross(p.a1).transpose();
    Db.block<1, 3>(k, 9 + 3 * k) = -twice[k] * n.transpose();
  }
  out.gradient.noalias() += w * (Dm.transpose() * sm + Db.transpose() * sb);
  if (!want_hessian) return;

  Mat18& H = out.hessian;
  // Small fixed-size products: coefficient-based (lazyProduct) beats Eigen's GEMM path here.
  const Eigen::Matrix<double, 3, 18> CDm = (w * ref.C).lazyProduct(Dm);
  const Eigen::Matrix<double, 3, 18> CDb = (w * bend * ref.C).lazyProduct(Db);
  H.noalias() += Dm.transpose().lazyProduct(CDm);
  H.noalias() += Db.transpose().lazyProduct(CDb);
  // Second derivatives of the membrane strains, weighted by the membrane stresses.
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  H.block<3, 3>(3, 3) += w * sm(0) * I;
  H.block<3, 3>(6, 6) += w * sm(1) * I;
  H.block<3, 3>(3, 6) += w * sm(2) * I;
  H.block<3, 3>(6, 3) += w * sm(2) * I;
  // Second derivatives of b_k = r_k . n(a1 x a2), weighted by -twice_k * sb_k.
  const Eigen::Matrix3d A1 = skew(p.a1), A2 = skew(p.a2);
  const Eigen::Matrix3d dn_da1 = -(P / j) * A2, dn_da2 = (P / j) * A1;
  for (int k = 0; k < 3; ++k) {
    const double c = -twice[k] * sb(k) * w;
    const double rn = r[k].dot(n);
    // Hessian of r . m/|m| in m.
    const Eigen::Matrix3d Hm =
        (-(r[k] * n.transpose() + n * r[k].transpose()) + 3.0 * rn * n * n.transpose() - rn * I) / (j * j);
    const Eigen::Matrix3d H11 = -A2 * Hm * A2;
    const Eigen::Matrix3d H22 = -A1 * Hm * A1;
    const Eigen::Matrix3d H12 = A2 * Hm * A1 - skew(g[k]);
    const int rk = 9 + 3 * k;
    H.block<3, 3>(3, 3) += c * H11;
    H.block<3, 3>(6, 6) += c * H22;
    H.block<3, 3>(3, 6) += c * H12;
    H.block<3, 3>(6, 3) += c * H12.transpose();
    H.block<3, 3>(rk, 3) += c * dn_da1;
    H.block<3, 3>(3, rk) += c * dn_da1.transpose();
    H.block<3, 3>(rk, 6) += c * dn_da2;
    H.block<3, 3>(6, rk) += c * dn_da2.transpose();
  }
}

double add_pressure(const SurfacePoint& p, double pressure, double weight, bool want_gradient,
                    bool want_hessian, Vec18& g, Mat18& H) {
  const Vec3 m = p.a1.cross(p.a2);
  const double volume = weight * p.x.dot(m) / 3.0;
  const double c = -pressure * weight / 3.0;
  if (want_gradient) {
    g.segment<3>(0) += c * m;
    g.segment<3>(3) += c * p.a2.cross(p.x);
    g.segment<3>(6) += c * p.x.cross(p.a1);
  }
  if (want_hessian) {
    // x . (a1 x a2) is trilinear: d2/dx da1 = -[a2]x, d2/dx da2 = [a1]x, d2/da1 da2 = -[x]x.
    const Eigen::Matrix3d Xa1 = -c * skew(p.a2), Xa2 = c * skew(p.a1), A1a2 = -c * skew(p.x);
    H.block<3, 3>(0, 3) += Xa1;
    H.block<3, 3>(3, 0) += Xa1.transpose();
    H.block<3, 3>(0, 6) += Xa2;
    H.block<3, 3>(6, 0) += Xa2.transpose();
    H.block<3, 3>(3, 6) += A1a2;
    H.block<3, 3>(6, 3) += A1a2.transpose();
  }
  return volume;
}

}  // namespace tendril::loop_shell
