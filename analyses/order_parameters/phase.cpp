// Phase classifier from the order parameters (docs/order-parameters.md, "Phases").
#include <cmath>
#include <sstream>

#include "order_parameters.hpp"

namespace tendril::order {

Phase classify(const PhaseInput& in, const PhaseThresholds& t) {
  std::ostringstream why;
  why.precision(4);
  const double n = std::abs(in.winding);
  const bool twisted = in.torsion > t.torsion;
  const bool sheet_contact = in.contact_fraction > t.contact_fraction;
  const bool chiral = in.chirality > t.chirality;
  const bool ordered = in.D < t.disorder;
  const bool bundle = n >= 1.5;
  if (in.contacts == 0) {
    why << "no self-contact (before first contact)";
    return {"ring", why.str()};
  }
  if (twisted || sheet_contact) {
    if (twisted) why << "torsion " << in.torsion << " > " << t.torsion;
    if (sheet_contact) why << (twisted ? "; " : "") << "contact fraction " << in.contact_fraction << " > " << t.contact_fraction;
    return {"warped", why.str()};
  }
  if (bundle && !chiral) {
    why << "winding " << n << " >= 1.5, chirality " << in.chirality << " <= " << t.chirality << ", torsion " << in.torsion
        << " <= " << t.torsion;
    return {"folded", why.str()};
  }
  // A chiral bundle: its n strands twist about each other like a rope (a three-strand bundle in
  // a sheet of gamma = 400 does). Still a fold of the ring, so folded -- but only when the
  // winding is a whole number >= 2 matching the strands counted through a half-plane: between
  // folds (and on a spiral) the winding takes fractional values of either size.
  const double whole = std::round(n);
  if (bundle && chiral && whole >= 2 && std::abs(n - whole) < 0.05 && in.strands == static_cast<int>(whole)) {
    why << "a chiral bundle: winding " << n << " and " << in.strands << " strands, chirality " << in.chirality << " > "
        << t.chirality << ", torsion " << in.torsion << " <= " << t.torsion;
    return {"folded", why.str()};
  }
  if (ordered && chiral) {
    why << "D " << in.D << " < " << t.disorder << ", chirality " << in.chirality << " > " << t.chirality;
    return {"spiral", why.str()};
  }
  if (!ordered && !bundle && n < 0.5) {
    why << "D " << in.D << " >= " << t.disorder << ", winding " << n << " < 0.5, torsion " << in.torsion << " <= " << t.torsion;
    return {"classical", why.str()};
  }
  why << "D " << in.D << ", chirality " << in.chirality << ", winding " << in.winding << ", torsion " << in.torsion
      << ": no phase's conditions hold";
  return {"mixed", why.str()};
}

}  // namespace tendril::order
