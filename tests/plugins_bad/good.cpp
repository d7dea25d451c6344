// A valid plugin outside the default search path, found only through an extra folder.
#include <memory>

#include <tendril/plugin.hpp>

namespace {
void register_types(tendril::Registry& r) {
  tendril::Schema s;
  s.real("stiffness", "N/m", "unused").defaults(1.0);
  r.add_element("test_good_element", "test element that is never built", s,
                [](const tendril::ElementArgs&) -> std::unique_ptr<tendril::Element> { return nullptr; });
  r.add_observer("test_good_observer", "test observer that is never built", tendril::Schema{},
                 [](const tendril::ObserverArgs&) -> std::unique_ptr<tendril::Observer> { return nullptr; });
}
}  // namespace

TENDRIL_PLUGIN("test_good", register_types)
