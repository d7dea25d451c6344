// Plugin entry: registers the `vtk` observer.
#include <memory>

#include <tendril/plugin.hpp>

#include "contact_points_observer.hpp"
#include "vtk_observer.hpp"

namespace {

void register_types(tendril::Registry& r) {
  tendril::Schema s;
  s.string("folder", "folder for the .vtu/.pvd files, relative to the run's output folder").defaults(std::string("vtk"));
  s.string("prefix", "file name stem (default: the body's name; with several bodies, <prefix>_<body>)").optional();
  s.string("format", "ascii, or binary (inline base64, smaller and faster)")
      .defaults(std::string("binary"))
      .one_of({"ascii", "binary"});
  r.add_observer("vtk", "ParaView output: one .vtu per body and step, and a .pvd series per body", s,
                 [](const tendril::ObserverArgs& a) -> std::unique_ptr<tendril::Observer> {
                   return std::make_unique<tendril::analyses::VtkObserver>(a);
                 });
  tendril::Schema c;
  c.string("folder", "folder for the .vtu/.pvd files, relative to the run's output folder").defaults(std::string("vtk"));
  c.string("prefix", "file name stem: <folder>/<prefix>.pvd, <prefix>_<step>.vtu").defaults(std::string("contacts"));
  c.string("format", "ascii, or binary (inline base64)").defaults(std::string("binary")).one_of({"ascii", "binary"});
  c.string("interaction", "only this interaction's contacts (default: every interaction's)").optional();
  r.add_observer("contact_points",
                 "ParaView output of the active contacts: one point per contact with normal, forces, gap, stick/slip, "
                 "pair kind; a .pvd series",
                 c, [](const tendril::ObserverArgs& a) -> std::unique_ptr<tendril::Observer> {
                   return std::make_unique<tendril::analyses::ContactPointsObserver>(a);
                 });
}

}  // namespace

TENDRIL_PLUGIN("vtk", register_types)
