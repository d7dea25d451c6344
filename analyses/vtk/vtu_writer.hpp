#pragma once
// Writes one VTK XML UnstructuredGrid (.vtu) piece as text. Format reference: "VTK File
// Formats" (VTK User's Guide, XML formats section; https://docs.vtk.org/en/latest/design_documents/VTKFileFormats.html).
// "binary" is inline base64: each DataArray is base64 of [UInt64 byte count][raw data],
// encoded as one stream (header_type="UInt64", uncompressed).
#include <cstdint>
#include <string>
#include <vector>

namespace tendril::analyses {

enum class VtuFormat { Ascii, Binary };

struct VtuArray {
  std::string name;
  int components = 1;
  std::vector<double> values;  // components per tuple
};

struct VtuPiece {
  std::vector<double> points;              // 3 per point
  std::vector<std::int64_t> connectivity;  // point indices of all cells
  std::vector<std::int64_t> offsets;       // end of each cell in connectivity
  std::vector<std::uint8_t> types;         // VTK cell type per cell
  std::vector<VtuArray> point_data;
  std::vector<VtuArray> cell_data;
  double time = 0.0;                       // stored as FieldData "TimeValue"
};

std::string write_vtu(const VtuPiece& piece, VtuFormat format);

// Escapes a string for use inside an XML attribute value.
std::string xml_escape(const std::string& s);

}  // namespace tendril::analyses
