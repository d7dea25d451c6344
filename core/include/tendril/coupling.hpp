#pragma once
// Groups of global node indices whose DOFs one contribution couples (one group per element,
// per contact pair, ...). Stored flat (CSR) because a body may have 10^5 groups.
#include <initializer_list>
#include <vector>

namespace tendril {

class CouplingList {
 public:
  void clear() { offset_.assign(1, 0); node_.clear(); }
  void add(std::initializer_list<int> nodes) { node_.insert(node_.end(), nodes); offset_.push_back(int(node_.size())); }
  void add(const int* nodes, int count) { node_.insert(node_.end(), nodes, nodes + count); offset_.push_back(int(node_.size())); }
  int size() const { return int(offset_.size()) - 1; }
  int group_size(int g) const { return offset_[g + 1] - offset_[g]; }
  const int* group(int g) const { return node_.data() + offset_[g]; }
  const std::vector<int>& offsets() const { return offset_; }
  const std::vector<int>& nodes() const { return node_; }

 private:
  std::vector<int> offset_{0};
  std::vector<int> node_;
};

}  // namespace tendril
