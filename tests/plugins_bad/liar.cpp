// A valid plugin whose manifest promises a type it does not register.
#include <memory>

#include <tendril/plugin.hpp>

namespace {
void register_types(tendril::Registry& r) {
  r.add_element("test_liar_other", "registered, but not the type the manifest lists", tendril::Schema{},
                [](const tendril::ElementArgs&) -> std::unique_ptr<tendril::Element> { return nullptr; });
}
}  // namespace

TENDRIL_PLUGIN("test_liar", register_types)
