#include "pvd_writer.hpp"

#include <tendril/output.hpp>

#include "vtu_writer.hpp"

namespace tendril::analyses {

std::string write_pvd(const std::vector<PvdEntry>& entries) {
  std::string out = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& e : entries)
    out += "<DataSet timestep=\"" + format_double(e.time) + "\" group=\"\" part=\"0\" file=\"" +
           xml_escape(e.file) + "\"/>\n";
  out += "</Collection>\n</VTKFile>\n";
  return out;
}

}  // namespace tendril::analyses
