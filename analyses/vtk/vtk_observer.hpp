#pragma once
// `vtk` observer: per observed step one .vtu per body (the element's output geometry and
// fields, plus the node fields the kernel knows: displacement and, for 6-DOF nodes, rotation
// vector and directors d1 d2 d3 = columns of R), and per body a .pvd listing the series,
// rewritten after each step so ParaView can open a running simulation.
#include <array>
#include <chrono>
#include <string>
#include <vector>

#include <tendril/run.hpp>

#include "pvd_writer.hpp"
#include "vtu_writer.hpp"

namespace tendril::analyses {

class VtkObserver : public Observer {
 public:
  explicit VtkObserver(const ObserverArgs& args);
  void observe(const Run& run, const StepInfo& info) override;
  void end(const Run& run, bool success) override;
  void flush(const Run& run) override;  // the .pvd as it stands (before a periodic checkpoint)

  const std::string& folder() const { return folder_; }
  // File stem of body b's files: <folder>/<stem>.pvd, <folder>/<stem>_<step>.vtu.
  const std::string& stem(int b) const { return bodies_[b].stem; }

  // The piece for one body at the model's current state (public for tests).
  static VtuPiece make_piece(const Model& model, int body, const std::vector<std::array<double, 3>>* reference_points);

 private:
  struct BodyOutput {
    std::string stem;
    std::vector<PvdEntry> entries;
    bool reference_done = false;
    std::vector<std::array<double, 3>> reference_points;  // element's own points at the reference state
    bool pvd_written = false;
    double pvd_cost = 0.0;
    std::chrono::steady_clock::time_point pvd_time{};
  };
  void write_pvd_file(BodyOutput& b, bool force);
  void keep_history(BodyOutput& b, int before_step);
  bool started_ = false;

  std::string folder_;
  VtuFormat format_;
  std::vector<BodyOutput> bodies_;
};

}  // namespace tendril::analyses
