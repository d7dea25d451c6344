#include "mini_xml.hpp"

#include <cctype>
#include <stdexcept>

namespace test_xml {
namespace {

struct Parser {
  const std::string& s;
  std::size_t i = 0;

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("XML error at offset " + std::to_string(i) + ": " + what);
  }
  bool starts(const char* p) const { return s.compare(i, std::char_traits<char>::length(p), p) == 0; }
  void skip_space() {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  }
  void skip_past(const char* end) {
    std::size_t j = s.find(end, i);
    if (j == std::string::npos) fail(std::string("missing ") + end);
    i = j + std::char_traits<char>::length(end);
  }
  static std::string decode(const std::string& t) {
    std::string r;
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] != '&') { r += t[k]; continue; }
      std::size_t e = t.find(';', k);
      if (e == std::string::npos) throw std::runtime_error("XML error: bad entity");
      std::string ent = t.substr(k + 1, e - k - 1);
      if (ent == "amp") r += '&';
      else if (ent == "lt") r += '<';
      else if (ent == "gt") r += '>';
      else if (ent == "quot") r += '"';
      else if (ent == "apos") r += '\'';
      else throw std::runtime_error("XML error: unknown entity &" + ent + ";");
      k = e;
    }
    return r;
  }
  std::string name() {
    std::size_t b = i;
    while (i < s.size() && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '_' || s[i] == ':' || s[i] == '-' || s[i] == '.')) ++i;
    if (b == i) fail("expected a name");
    return s.substr(b, i - b);
  }
  void skip_misc() {  // whitespace, <?...?>, <!-- -->
    for (;;) {
      skip_space();
      if (starts("<?")) skip_past("?>");
      else if (starts("<!--")) skip_past("-->");
      else return;
    }
  }
  std::unique_ptr<Node> element() {
    if (!starts("<")) fail("expected '<'");
    ++i;
    auto n = std::make_unique<Node>();
    n->name = name();
    for (;;) {
      skip_space();
      if (starts("/>")) { i += 2; return n; }
      if (starts(">")) { ++i; break; }
      std::string a = name();
      skip_space();
      if (!starts("=")) fail("expected '=' after attribute " + a);
      ++i;
      skip_space();
      if (i >= s.size() || (s[i] != '"' && s[i] != '\'')) fail("expected a quoted value");
      char q = s[i++];
      std::size_t e = s.find(q, i);
      if (e == std::string::npos) fail("unterminated attribute value");
      if (n->attributes.count(a)) fail("duplicate attribute " + a);
      n->attributes[a] = decode(s.substr(i, e - i));
      i = e + 1;
    }
    for (;;) {  // content
      if (i >= s.size()) fail("unclosed element <" + n->name + ">");
      if (starts("</")) {
        i += 2;
        std::string close = name();
        if (close != n->name) fail("</" + close + "> closes <" + n->name + ">");
        skip_space();
        if (!starts(">")) fail("expected '>'");
        ++i;
        return n;
      }
      if (starts("<!--")) { skip_past("-->"); continue; }
      if (starts("<")) { n->children.push_back(element()); continue; }
      std::size_t e = s.find('<', i);
      if (e == std::string::npos) fail("unclosed element <" + n->name + ">");
      n->text += decode(s.substr(i, e - i));
      i = e;
    }
  }
};

}  // namespace

const Node* Node::child(const std::string& n) const {
  for (const auto& c : children)
    if (c->name == n) return c.get();
  return nullptr;
}
std::vector<const Node*> Node::all(const std::string& n) const {
  std::vector<const Node*> r;
  for (const auto& c : children)
    if (c->name == n) r.push_back(c.get());
  return r;
}
std::string Node::attr(const std::string& a) const {
  auto it = attributes.find(a);
  return it == attributes.end() ? std::string() : it->second;
}

std::unique_ptr<Node> parse(const std::string& text) {
  Parser p{text};
  p.skip_misc();
  auto root = p.element();
  p.skip_misc();
  if (p.i != text.size()) p.fail("content after the root element");
  return root;
}

}  // namespace test_xml
