#include "vtu_writer.hpp"

#include <bit>

#include <tendril/output.hpp>

#include "base64.hpp"

namespace tendril::analyses {
namespace {

const char* byte_order() {
  return std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
}

template <class T>
void append_ascii(std::string& out, const std::vector<T>& v, int per_line) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if constexpr (std::is_floating_point_v<T>)
      out += format_double(v[i]);
    else
      out += std::to_string(static_cast<long long>(v[i]));
    out += (per_line > 0 && (i + 1) % per_line == 0) ? '\n' : ' ';
  }
}

template <class T>
void append_binary(std::string& out, const std::vector<T>& v) {
  const std::uint64_t bytes = v.size() * sizeof(T);
  Base64Encoder enc(out);
  enc.add(&bytes, sizeof bytes);
  enc.add(v.data(), bytes);
  enc.finish();
}

template <class T>
void data_array(std::string& out, const char* type, const std::string& name, int components,
                const std::vector<T>& v, VtuFormat format, const char* extra = "") {
  out += "<DataArray type=\"";
  out += type;
  out += "\" Name=\"" + xml_escape(name) + "\"";
  if (components != 1) out += " NumberOfComponents=\"" + std::to_string(components) + "\"";
  out += extra;
  out += format == VtuFormat::Ascii ? " format=\"ascii\">\n" : " format=\"binary\">\n";
  if (format == VtuFormat::Ascii)
    append_ascii(out, v, components > 0 ? components : 1);
  else
    append_binary(out, v);
  out += "\n</DataArray>\n";
}

}  // namespace

std::string xml_escape(const std::string& s) {
  std::string r;
  for (char c : s) {
    switch (c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      case '\'': r += "&apos;"; break;
      default: r += c;
    }
  }
  return r;
}

std::string write_vtu(const VtuPiece& p, VtuFormat f) {
  const std::size_t npoints = p.points.size() / 3, ncells = p.types.size();
  std::string out;
  out += "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"";
  out += byte_order();
  out += "\" header_type=\"UInt64\">\n<UnstructuredGrid>\n";
  out += "<FieldData>\n";
  data_array(out, "Float64", "TimeValue", 1, std::vector<double>{p.time}, f, " NumberOfTuples=\"1\"");
  out += "</FieldData>\n";
  out += "<Piece NumberOfPoints=\"" + std::to_string(npoints) + "\" NumberOfCells=\"" + std::to_string(ncells) + "\">\n";
  out += "<PointData>\n";
  for (const auto& a : p.point_data) data_array(out, "Float64", a.name, a.components, a.values, f);
  out += "</PointData>\n<CellData>\n";
  for (const auto& a : p.cell_data) data_array(out, "Float64", a.name, a.components, a.values, f);
  out += "</CellData>\n<Points>\n";
  data_array(out, "Float64", "Points", 3, p.points, f);
  out += "</Points>\n<Cells>\n";
  data_array(out, "Int64", "connectivity", 1, p.connectivity, f);
  data_array(out, "Int64", "offsets", 1, p.offsets, f);
  data_array(out, "UInt8", "types", 1, p.types, f);
  out += "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return out;
}

}  // namespace tendril::analyses
