#pragma once
// The local (deformational) beam in the co-rotated element frame: a straight two-node
// Timoshenko beam whose only remaining DOFs are the axial elongation u and the nodal
// rotations theta1, theta2 (components along the element axes e1, e2, e3).
//
// Bending uses the interdependent interpolation of Reddy (1997): cubic deflection and
// quadratic rotation coupled through the shear parameter Phi = 12 EI / (kGA L^2), which
// reproduces the exact Timoshenko stiffness of a prismatic beam. With the end deflections
// removed by the co-rotated frame, the rotation block of one bending plane is
//   k = EI / (L (1 + Phi)) [[4 + Phi, 2 - Phi], [2 - Phi, 4 + Phi]].
// The constant shear force of that plane is V = (m1 + m2) / L, so the shear part of the
// energy is V^2 L / (2 kGA); the rest is bending.
#include <Eigen/Dense>

namespace tendril::beam {

// Section stiffnesses. Index 1 = bending about the element's e2 axis, 2 = about e3.
struct SectionStiffness {
  double EA = 0, GJ = 0, EI1 = 0, EI2 = 0, kGA = 0;
};

using Vec7 = Eigen::Matrix<double, 7, 1>;
using Mat7 = Eigen::Matrix<double, 7, 7>;

// Local DOFs d = [u, theta1 (3), theta2 (3)].
struct LocalBeam {
  Mat7 K = Mat7::Zero();
  double shear_compliance1 = 0, shear_compliance2 = 0;  // 1 / (kGA L) per plane, 0 if rigid

  LocalBeam(const SectionStiffness& s, double L) {
    K(0, 0) = s.EA / L;
    K(1, 1) = K(4, 4) = s.GJ / L;
    K(1, 4) = K(4, 1) = -s.GJ / L;
    auto plane = [&](int a, double EI, double& compliance) {
      const double phi = s.kGA > 0 ? 12.0 * EI / (s.kGA * L * L) : 0.0;
      const double c = EI / (L * (1.0 + phi));
      K(1 + a, 1 + a) = K(4 + a, 4 + a) = c * (4.0 + phi);
      K(1 + a, 4 + a) = K(4 + a, 1 + a) = c * (2.0 - phi);
      compliance = s.kGA > 0 ? 1.0 / (s.kGA * L) : 0.0;
    };
    plane(1, s.EI1, shear_compliance1);
    plane(2, s.EI2, shear_compliance2);
  }

  // Energy parts [bending, torsion, axial, shear] for local displacements d and forces f = K d.
  void energies(const Vec7& d, const Vec7& f, double out[4]) const {
    out[2] = 0.5 * d(0) * f(0);
    out[1] = 0.5 * (d(1) * f(1) + d(4) * f(4));
    const double plane1 = 0.5 * (d(2) * f(2) + d(5) * f(5));
    const double plane2 = 0.5 * (d(3) * f(3) + d(6) * f(6));
    const double V1 = f(2) + f(5), V2 = f(3) + f(6);  // L times the shear forces
    const double shear = 0.5 * (V1 * V1 * shear_compliance1 + V2 * V2 * shear_compliance2);
    out[3] = shear;
    out[0] = plane1 + plane2 - shear;
  }
};

}  // namespace tendril::beam
