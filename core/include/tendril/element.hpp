#pragma once
// An Element is one body: a set of finite elements of one kind evaluated in one loop.
#include <array>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "tendril/contribution.hpp"
#include "tendril/mesh.hpp"
#include "tendril/params.hpp"

namespace tendril {

// Geometry for output (VTK). Points are the body's nodes unless `points` is filled (e.g. a
// shell's limit surface evaluated at the control vertices).
struct OutputField {
  std::string name;
  int components = 1;
  std::vector<double> values;  // components per point (or per cell)
};
struct OutputGeometry {
  std::vector<std::array<double, 3>> points;  // empty: use the body's node positions
  int vtk_cell_type = 3;                      // 3 = VTK_LINE, 5 = VTK_TRIANGLE
  int nodes_per_cell = 2;
  std::vector<int> cells;                     // indices into points (or body-local nodes)
  std::vector<OutputField> point_fields;
  std::vector<OutputField> cell_fields;
};


// One term of a point of the body written over its nodes: x_point = sum of weight * x_node.
struct NodeWeight {
  int node;  // global index
  double weight;
};

// A body's contact surface, described once per topology: vertices are body points (weights
// over global nodes, like node_point), segments carry a radius (filaments), triangles a
// thickness (sheets; their middle surface). See contact_geometry.hpp for what the kernel
// builds from it.
struct ContactSurface {
  struct Segment { int v0, v1; double radius; };
  struct Triangle { int v0, v1, v2; double thickness; };
  std::vector<int> vertex_offset{0};  // vertex v: terms [vertex_offset[v], vertex_offset[v + 1])
  std::vector<NodeWeight> vertex_terms;
  std::vector<Segment> segments;
  std::vector<Triangle> triangles;
  int num_vertices() const { return int(vertex_offset.size()) - 1; }
  int add_vertex(const std::vector<NodeWeight>& terms) {
    vertex_terms.insert(vertex_terms.end(), terms.begin(), terms.end());
    vertex_offset.push_back(int(vertex_terms.size()));
    return num_vertices() - 1;
  }
};

// What a contact law needs of a body's material (Hertz's effective modulus and Mindlin's
// shear modulus): Young's modulus and Poisson's ratio of its surface. NaN where the element
// does not know (a beam given by section stiffnesses has no E; a bar has no Poisson's ratio).
struct ContactMaterial {
  double E = std::numeric_limits<double>::quiet_NaN();
  double nu = std::numeric_limits<double>::quiet_NaN();
};

// A node a body inserts between steps (Element::remesh): its reference and current position
// and orientation, and its velocities and accelerations (the first dofs_per_node() entries).
struct NewNode {
  double X[3] = {0, 0, 0};
  double Q[4] = {1, 0, 0, 0};
  double x[3] = {0, 0, 0};
  double q[4] = {1, 0, 0, 0};
  double v[6] = {0, 0, 0, 0, 0, 0};
  double a[6] = {0, 0, 0, 0, 0, 0};
};

struct ElementArgs {
  const Params& params;
  const Mesh& mesh;
  int first_node;          // global index of the body's node 0
  std::string body_name;
};

class Element : public Contribution {
 public:
  // 3 (positions) or 6 (positions + orientations) for every node of the body.
  virtual int dofs_per_node() const = 0;
  // Reference orientations of the body's nodes (4 per node) the element wants; called once
  // before the run. Default: the mesh's orientations, or identity.
  virtual void reference_orientations(double* Q) const;

  // Mass: local mass matrices, one per coupling group (same groups as couplings()).
  virtual bool has_mass() const { return false; }
  virtual void mass(const StateView&, LocalSink&) {}

  // The body point that node `node` (global index) stands for, as weights over the body's
  // nodes (they sum to 1). A force the scene puts on the node acts at this point: its nodal
  // forces are weight * F. Elements that interpolate their nodes keep the default (the node
  // itself); a subdivision surface, whose control nodes lie off the surface, returns the
  // limit-point mask.
  virtual std::vector<NodeWeight> node_point(int node) const { return {{node, 1.0}}; }

  virtual OutputGeometry output(const StateView& state) const;
  // The body's contact surface (topology; called when a contact model is built). Default: none.
  virtual ContactSurface contact_surface() const { return {}; }
  // The material of that surface, for contact laws when a scene does not give one. Default:
  // unknown (both NaN).
  virtual ContactMaterial contact_material() const { return {}; }

  // Topology change between steps (growth by insertion, docs/architecture.md): true when the
  // body may insert nodes. System::remesh() then calls remesh() at every committed state; the
  // element changes its own cells and couplings and returns the nodes it added, which become
  // the global nodes first_node() + (its node count before the call) + k. A remeshing body
  // must be the model's last (its new nodes are appended). Default: a fixed mesh.
  virtual bool remeshes() const { return false; }
  virtual std::vector<NewNode> remesh(const StateView& /*committed*/) { return {}; }

 protected:
  explicit Element(const ElementArgs& args) : mesh_(args.mesh), first_node_(args.first_node) {}
  const Mesh& mesh() const { return mesh_; }
  int first_node() const { return first_node_; }

 private:
  Mesh mesh_;
  int first_node_;
};

}  // namespace tendril
