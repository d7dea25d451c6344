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

// A resumed run (first observed step > 0) continues a series: the entries of the earlier run's
// <folder>/<stem>.pvd before `before_step` whose <stem>_<step>.vtu files are still there.
std::vector<PvdEntry> read_pvd_before(const std::string& folder, const std::string& stem, int before_step);

}  // namespace tendril::analyses
