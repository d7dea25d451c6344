#include "contact_law/section_slip.hpp"

#include <Eigen/Geometry>

namespace tendril::contact_law {
namespace {

Mat3 cross_matrix(const Vec3& v) {
  Mat3 m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

Eigen::Quaterniond quat(const double* q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]); }

}  // namespace

Vec3 turned_normal(const double* q, const double* q0, const Vec3& n0) {
  return (quat(q) * quat(q0).conjugate()).normalized() * n0;
}

Vec3 section_offset(const SectionPoint* p, int n) {
  Vec3 o = Vec3::Zero();
  for (int k = 0; k < n; ++k)
    if (p[k].rotates) o += p[k].arm * p[k].m;
  return o;
}

SectionTerms section_terms(const double* c, const SectionPoint* p, int n, const FrictionResult& f, bool symmetric) {
  SectionTerms t;
  t.moment = Eigen::VectorXd::Zero(3 * n);
  t.K_xe = t.K_ex = t.K_ee = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  const Mat3& T = f.tangent;
  const Mat3 Txy = f.tangent + f.tangent_normal;
  const Mat3 F = cross_matrix(f.force);
  for (int k = 0; k < n; ++k) {
    if (!p[k].rotates) continue;
    const Mat3 Mk = cross_matrix(p[k].m);
    const double ak = p[k].arm;
    t.moment.segment<3>(3 * k) = ak * p[k].m.cross(f.force);
    for (int l = 0; l < n; ++l) {
      t.K_xe.block<3, 3>(3 * l, 3 * k) = c[l] * ak * T * Mk;
      t.K_ex.block<3, 3>(3 * k, 3 * l) = -ak * c[l] * Mk * Txy;
      if (p[l].rotates) t.K_ee.block<3, 3>(3 * k, 3 * l) = ak * p[l].arm * Mk * T * cross_matrix(p[l].m);
    }
    Mat3 G = F * Mk;
    if (symmetric) G = 0.5 * (G + G.transpose()).eval();
    t.K_ee.block<3, 3>(3 * k, 3 * k) -= ak * G;
  }
  return t;
}

}  // namespace tendril::contact_law
