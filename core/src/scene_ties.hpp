#pragma once
// Internal: the scene's top-level `ties:` list (docs/scene-format.md, "Ties"): mirror ties
// (symmetry planes, clamps through a ghost row) and explicit ties between DOFs of any bodies.
#include <yaml-cpp/yaml.h>

#include <string>

#include "tendril/model.hpp"
#include "yaml_params.hpp"

namespace tendril::detail {

// Checks keys and values of `ties` (body names against the scene's `bodies` list).
void validate_ties(const YAML::Node& ties, const YAML::Node& bodies, const std::string& file, Problems& problems);

// Adds the ties of a validated list to `model` (bodies, boundary conditions and loads added,
// not yet finalized), and holds the odd components of nodes on mirror planes. Throws
// InputError for what needs positions: a node without a mirror image, an empty selection.
void add_ties(const YAML::Node& ties, const std::string& file, Model& model);

}  // namespace tendril::detail
