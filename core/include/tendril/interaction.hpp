#pragma once
// An interaction couples bodies or acts on them from outside: contact laws, confinement
// fields, rigid cavities. It is the ContactModel of the architecture. Its candidate search
// runs in begin_step() (contribution.hpp), once per step; evaluate() is the narrow phase.
#include <string>
#include <vector>

#include "tendril/contribution.hpp"
#include "tendril/element.hpp"
#include "tendril/params.hpp"

namespace tendril {

struct BodyRef {
  std::string name;
  int first_node = 0;
  int num_nodes = 0;
  const Element* element = nullptr;  // geometry (contact_surface) and DOF count
};

struct InteractionArgs {
  const Params& params;
  std::vector<BodyRef> bodies;  // the bodies the scene names under `bodies:` (all when omitted)
};

// One active contact at a state, for analyses (contact fraction, force chains) and output.
// Bodies are indices into the interaction's bodies (-1: a wall or field, not a body).
struct ContactRecord {
  int body_a = -1, body_b = -1;
  int primitive_a = -1, primitive_b = -1;  // indices into the bodies' contact surfaces (-1: none)
  double point[3] = {0, 0, 0};             // contact point (on the middle surface of a)
  double normal[3] = {0, 0, 0};            // unit normal, from a towards b
  double gap = 0.0;                        // signed; negative = overlap
  double normal_force = 0.0;               // magnitude (>= 0)
  double tangential_force[3] = {0, 0, 0};  // friction force on a
  bool slipping = false;                   // stick (false) or slip (true)
  int kind = -1;                           // the model's pair kind (its doc names them), -1: none
};

class ContactModel : public Contribution {
 public:
  // The active contacts at a state (after evaluate()); empty for models that keep none.
  virtual std::vector<ContactRecord> contacts(const StateView&) const { return {}; }
};

}  // namespace tendril
