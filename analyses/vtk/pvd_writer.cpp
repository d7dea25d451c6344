#include "pvd_writer.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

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

// A resumed run (first observed step > 0) continues the series: the earlier run's .pvd
// entries before that step whose .vtu files are still there.
std::vector<PvdEntry> read_pvd_before(const std::string& folder, const std::string& stem, int before_step) {
  std::vector<PvdEntry> out;
  std::FILE* f = std::fopen((std::filesystem::path(folder) / (stem + ".pvd")).c_str(), "r");
  if (!f) return out;
  std::string text;
  char buf[1 << 16];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
  std::fclose(f);
  const std::string ts = "<DataSet timestep=\"", fk = " file=\"";
  for (std::size_t pos = 0; (pos = text.find(ts, pos)) != std::string::npos;) {
    pos += ts.size();
    const auto t_end = text.find('"', pos);
    const auto f_at = text.find(fk, pos);
    if (t_end == std::string::npos || f_at == std::string::npos) break;
    const auto f_end = text.find('"', f_at + fk.size());
    if (f_end == std::string::npos) break;
    const std::string file = text.substr(f_at + fk.size(), f_end - f_at - fk.size());
    // <stem>_<step>.vtu, as observe() names them
    int step = -1;
    if (file.size() > stem.size() + 5 && file.compare(0, stem.size() + 1, stem + "_") == 0)
      step = std::atoi(file.c_str() + stem.size() + 1);
    std::error_code ec;
    if (step < 0 || step >= before_step || !std::filesystem::exists(std::filesystem::path(folder) / file, ec)) continue;
    out.push_back({step, std::strtod(text.c_str() + pos, nullptr), file});
  }
  return out;
}

}  // namespace tendril::analyses
