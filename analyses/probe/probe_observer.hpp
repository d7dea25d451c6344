#pragma once
// `probe` observer: positions, displacements and (for 6-DOF nodes) rotations of chosen nodes
// over time, as CSV:
//   step,time,load_factor,node<N>.x,.y,.z,.ux,.uy,.uz[,.rx,.ry,.rz],...
// The rotation is the rotation vector of q Q^-1 (current relative to reference, spatial).
#include <string>
#include <vector>

#include <tendril/run.hpp>

#include <tendril/flush_clock.hpp>

namespace tendril::analyses {

class ProbeObserver : public Observer {
 public:
  explicit ProbeObserver(const ObserverArgs& args);
  void begin(const Run& run) override;
  void observe(const Run& run, const StepInfo& info) override;
  void end(const Run& run, bool success) override;
  void flush(const Run&) override { flush(); }

  const std::vector<int>& nodes() const { return nodes_; }  // global indices, in column order
  const std::string& path() const { return path_; }

 private:
  void make_header(const Model& model);
  void flush();

  std::string path_;
  FlushClock clock_;
  std::vector<int> nodes_;
  std::vector<std::vector<NodeWeight>> points_;  // per probed node: the body point it stands for
  std::string header_;
  bool started_ = false;  // a resumed run (first step > 0) keeps the file's earlier rows
  std::string body_;
};

}  // namespace tendril::analyses
