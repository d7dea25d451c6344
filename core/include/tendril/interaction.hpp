#pragma once
// An interaction couples bodies or acts on them from outside: contact laws, confinement
// fields, rigid cavities. It is the ContactModel of the architecture.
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
  const Element* element = nullptr;  // geometry (contact_primitives) and DOF count
};

struct InteractionArgs {
  const Params& params;
  std::vector<BodyRef> bodies;  // the bodies the scene names under `bodies:` (all when omitted)
};

class ContactModel : public Contribution {
 public:
  // Broad and narrow phase before an evaluation; may change couplings() (and then must bump
  // topology_version()). Called by the kernel before every evaluate().
  virtual void update(const StateView&) {}
  // Observer-facing numbers: contact count, dissipated energy, ... by name.
  virtual std::vector<std::pair<std::string, double>> statistics() const { return {}; }
};

}  // namespace tendril
