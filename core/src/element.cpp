#include "tendril/element.hpp"

namespace tendril {

void Element::reference_orientations(double* Q) const {
  const int n = mesh_.num_nodes();
  for (int i = 0; i < n; ++i) {
    if (!mesh_.orientations.empty()) {
      for (int k = 0; k < 4; ++k) Q[4 * i + k] = mesh_.orientations[i][k];
    } else {
      Q[4 * i] = 1.0;
      Q[4 * i + 1] = Q[4 * i + 2] = Q[4 * i + 3] = 0.0;
    }
  }
}

OutputGeometry Element::output(const StateView&) const {
  OutputGeometry g;
  g.nodes_per_cell = mesh_.nodes_per_cell;
  g.vtk_cell_type = mesh_.nodes_per_cell == 3 ? 5 : 3;
  g.cells = mesh_.cells;
  return g;
}

}  // namespace tendril
