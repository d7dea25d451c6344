// Pointwise Kirchhoff-Love energy: derivatives against central finite differences, and the
// energy against closed forms (pure stretch, pure bending).
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "kirchhoff_love.hpp"
#include "tangent_kernel.hpp"

using namespace tendril::loop_shell;

namespace {

SurfacePoint from_vector(const Vec18& z) {
  SurfacePoint p;
  p.x = z.segment<3>(0); p.a1 = z.segment<3>(3); p.a2 = z.segment<3>(6);
  p.a11 = z.segment<3>(9); p.a22 = z.segment<3>(12); p.a12 = z.segment<3>(15);
  return p;
}

ReferencePoint reference_of(const SurfacePoint& P, double K, double nu, double weight) {
  ReferencePoint r;
  r.metric = {P.a1.dot(P.a1), P.a2.dot(P.a2), P.a1.dot(P.a2)};
  r.curvature = curvature(P);
  r.C = voigt_elasticity(K, nu, r.metric);
  r.weight = weight;
  return r;
}

double total(const Vec18& z, const ReferencePoint& ref, double h, double p) {
  PointEnergy e;
  add_kirchhoff_love(from_vector(z), ref, h, false, false, e);
  Vec18 g = Vec18::Zero();
  Mat18 H = Mat18::Zero();
  const double V = add_pressure(from_vector(z), p, ref.weight, false, false, g, H);
  return e.membrane + e.bending - p * V;
}

}  // namespace

TEST(KirchhoffLove, DerivativesMatchFiniteDifferences) {
  std::mt19937 rng(11);
  std::normal_distribution<double> G(0.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    Vec18 Z, z;
    for (int i = 0; i < 18; ++i) Z(i) = G(rng);
    Z.segment<3>(3) += Eigen::Vector3d(2, 0, 0);  // well-conditioned tangents
    Z.segment<3>(6) += Eigen::Vector3d(0, 2, 0);
    for (int i = 0; i < 18; ++i) z(i) = Z(i) + 0.2 * G(rng);
    const double h = 0.3, p = 0.7;
    const ReferencePoint ref = reference_of(from_vector(Z), 5.0, 0.3, 0.8);
    PointEnergy e;
    add_kirchhoff_love(from_vector(z), ref, h, true, true, e);
    Vec18 g = e.gradient;
    Mat18 H = e.hessian;
    add_pressure(from_vector(z), p, ref.weight, true, true, g, H);
    EXPECT_NEAR((H - H.transpose()).norm(), 0.0, 1e-12 * H.norm());
    const double d = 1e-6;
    for (int i = 0; i < 18; ++i) {
      Vec18 zp = z, zm = z;
      zp(i) += d; zm(i) -= d;
      const double fd = (total(zp, ref, h, p) - total(zm, ref, h, p)) / (2 * d);
      EXPECT_NEAR(g(i), fd, 1e-6 * (1 + std::abs(fd))) << "gradient " << i;
      PointEnergy ep, em;
      add_kirchhoff_love(from_vector(zp), ref, h, true, false, ep);
      add_kirchhoff_love(from_vector(zm), ref, h, true, false, em);
      Mat18 dummy = Mat18::Zero();
      add_pressure(from_vector(zp), p, ref.weight, true, false, ep.gradient, dummy);
      add_pressure(from_vector(zm), p, ref.weight, true, false, em.gradient, dummy);
      const Vec18 col = (ep.gradient - em.gradient) / (2 * d);
      EXPECT_NEAR((H.col(i) - col).norm(), 0.0, 1e-6 * (1 + col.norm())) << "hessian column " << i;
    }
  }
}

TEST(KirchhoffLove, ClosedFormStretchAndBending) {
  // Flat reference with orthonormal tangents: equibiaxial stretch lambda gives
  // W = K (1 + nu) e^2 with e = (lambda^2 - 1)/2 (membrane; area weight 1), and a cylinder
  // of curvature kappa gives W = D kappa^2 / 2 with D = K h^2 / 12 (bending).
  const double K = 3.0, nu = 0.25, h = 0.1, lambda = 1.1, kappa = 0.4;
  SurfacePoint P{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  const ReferencePoint ref = reference_of(P, K, nu, 1.0);
  SurfacePoint s = P;
  s.a1 *= lambda; s.a2 *= lambda;
  PointEnergy e;
  add_kirchhoff_love(s, ref, h, false, false, e);
  const double eps = 0.5 * (lambda * lambda - 1);
  EXPECT_NEAR(e.membrane, K * (1 + nu) * eps * eps, 1e-14);
  EXPECT_NEAR(e.bending, 0.0, 1e-16);
  SurfacePoint c = P;
  c.a11 = {0, 0, kappa};  // x(theta) = (theta1, theta2, kappa theta1^2 / 2) at theta = 0
  PointEnergy b;
  add_kirchhoff_love(c, ref, h, false, false, b);
  EXPECT_NEAR(b.membrane, 0.0, 1e-16);
  EXPECT_NEAR(b.bending, 0.5 * K * h * h / 12 * kappa * kappa, 1e-14);
}

// The element's tangent contraction (tangent_kernel.hpp) against its definition,
// K = sum_q (T_q (x) I3)^T H_q (T_q (x) I3) with the full 18 x 18 point Hessian, for a regular
// 12-node patch and a 13-node one (size known only at run time), in every kernel variant
// this CPU can run.
namespace tendril::loop_shell {
namespace tangent_generic { void contract_tangent(const TangentPoints& p, double* K); }
#ifdef TENDRIL_TANGENT_X86_64_V3
namespace tangent_x86_64_v3 { void contract_tangent(const TangentPoints& p, double* K); }
#endif
}  // namespace tendril::loop_shell

TEST(TangentKernel, MatchesTheFullContractionInEveryVariant) {
  using Kernel = void (*)(const TangentPoints&, double*);
  std::vector<std::pair<const char*, Kernel>> kernels{{"generic", tangent_generic::contract_tangent}};
#ifdef TENDRIL_TANGENT_X86_64_V3
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
    kernels.push_back({"x86-64-v3", tangent_x86_64_v3::contract_tangent});
#endif
  std::mt19937 rng(5);
  std::normal_distribution<double> G(0.0, 1.0);
  for (int n : {12, 13}) {
    const int m = 3 * n, nq = 3;
    std::vector<std::vector<double>> tables(nq, std::vector<double>(6 * n));
    TangentPoints tp;
    tp.n = n;
    tp.points = nq;
    Eigen::MatrixXd K_ref = Eigen::MatrixXd::Zero(m, m);
    for (int q = 0; q < nq; ++q) {
      for (double& v : tables[q]) v = G(rng);
      Vec18 Z;
      for (int i = 0; i < 18; ++i) Z(i) = G(rng);
      Z.segment<3>(3) += Eigen::Vector3d(2, 0, 0);
      Z.segment<3>(6) += Eigen::Vector3d(0, 2, 0);
      Vec18 z = Z;
      for (int i = 0; i < 18; ++i) z(i) += 0.2 * G(rng);
      const ReferencePoint ref = reference_of(from_vector(Z), 5.0, 0.3, 0.8);
      PointRows pr;
      add_kirchhoff_love(from_vector(z), ref, 0.3, true, true, pr);
      add_pressure(from_vector(z), 0.7, ref.weight, true, true, pr.gradient, pr.rows);
      Mat18 H = Mat18::Zero();
      add_full_hessian(pr, H);
      Eigen::MatrixXd B = Eigen::MatrixXd::Zero(18, m);  // T (x) I3
      for (int k = 0; k < 6; ++k)
        for (int a = 0; a < n; ++a)
          for (int i = 0; i < 3; ++i) B(3 * k + i, 3 * a + i) = tables[q][k * n + a];
      K_ref += B.transpose() * H * B;
      tp.T[q] = tables[q].data();
      Eigen::Map<HessianRows>(tp.rows[q]) = pr.rows;
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(tp.normal_block[q]) = pr.normal_block;
      Eigen::Map<Vec3>(tp.normal[q]) = pr.normal;
    }
    for (const auto& [name, kernel] : kernels) {
      std::vector<double> K(std::size_t(m) * m);
      kernel(tp, K.data());
      const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Km(K.data(), m, m);
      EXPECT_LT((Km - K_ref).norm(), 1e-12 * K_ref.norm()) << name << ", n = " << n;
    }
  }
}
