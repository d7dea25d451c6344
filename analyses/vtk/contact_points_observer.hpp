#pragma once
// `contact_points` observer: per observed step one .vtu holding one point (a VTK vertex) per
// active contact of the scene's contact models (ContactModel::contacts), with the contact's
// normal, normal and tangential force vectors, gap, stick/slip state, pair kind, interaction
// and bodies; and a .pvd listing the series. Files are written atomically; a step without
// contacts writes an empty piece, so the series has no holes; a resumed run keeps the earlier
// run's entries before its first step.
#include <string>
#include <vector>

#include <tendril/run.hpp>

#include "pvd_writer.hpp"
#include "vtu_writer.hpp"

namespace tendril::analyses {

class ContactPointsObserver : public Observer {
 public:
  explicit ContactPointsObserver(const ObserverArgs& args);
  void observe(const Run& run, const StepInfo& info) override;
  void end(const Run& run, bool success) override;
  void flush(const Run& run) override;  // the .pvd as it stands (before a periodic checkpoint)

  // The piece at the model's current state (public for tests).
  VtuPiece make_piece(const Model& model) const;
  const std::string& folder() const { return folder_; }
  const std::string& stem() const { return stem_; }

 private:
  std::string folder_, stem_;
  VtuFormat format_;
  int interaction_ = -1;  // -1: every interaction
  std::vector<PvdEntry> entries_;
  bool started_ = false;
};

}  // namespace tendril::analyses
