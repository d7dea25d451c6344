#pragma once
// The displacement component that displacement control follows and stop.displacement watches.
#include <tendril/model.hpp>

#include "settings.hpp"

namespace tendril::statics {

struct ControlDof {
  int node = -1;       // global node
  int component = 0;   // 0, 1, 2 = ux, uy, uz
  int equation = -1;   // free equation of that DOF
  // Current displacement x - X of the component.
  double displacement(const Model& m) const {
    return m.state().x[3 * node + component] - m.reference_positions()[3 * node + component];
  }
};

// Finds node and equation; throws InputError at spec.where if the node does not exist or the
// DOF is constrained (a constrained DOF cannot be controlled by the load).
ControlDof resolve_control(const ControlSpec& spec, const Model& model);

}  // namespace tendril::statics
