#pragma once
// A small XML reader for checking what the vtk observer writes: elements, attributes and
// text; the prolog (<?xml ...?>) and comments are skipped; the five predefined entities are
// decoded. Throws std::runtime_error on malformed input (unclosed or mismatched tags).
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace test_xml {

struct Node {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;  // concatenated character data directly inside this element
  std::vector<std::unique_ptr<Node>> children;

  const Node* child(const std::string& n) const;           // first child named n, or null
  std::vector<const Node*> all(const std::string& n) const;  // all children named n
  std::string attr(const std::string& a) const;           // "" when absent
};

std::unique_ptr<Node> parse(const std::string& text);

}  // namespace test_xml
