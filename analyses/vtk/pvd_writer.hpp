#pragma once
// A ParaView data collection (.pvd): the list of a body's VTU files with their times, so
// ParaView opens the whole series (and can reopen it while the run is still going).
#include <string>
#include <vector>

namespace tendril::analyses {

struct PvdEntry {
  int step = 0;
  double time = 0.0;
  std::string file;  // relative to the .pvd's folder
};

std::string write_pvd(const std::vector<PvdEntry>& entries);

}  // namespace tendril::analyses
