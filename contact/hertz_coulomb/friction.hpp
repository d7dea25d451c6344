#pragma once
// Coulomb stick–slip friction of the shared contact law (contact/law), under this plugin's names.
#include <contact_law/friction.hpp>

namespace tendril::hertz_coulomb {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using contact_law::carry_over;
using contact_law::friction_exact;
using contact_law::friction_lagged;
using contact_law::FrictionCoefficients;
using contact_law::FrictionHistory;
using contact_law::FrictionLag;
using contact_law::FrictionResult;
using contact_law::new_contact;
using contact_law::NormalOfDistance;
using contact_law::slip_latched;

}  // namespace tendril::hertz_coulomb
