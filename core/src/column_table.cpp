#include "tendril/column_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "tendril/output.hpp"

namespace tendril {

ColumnTable::ColumnTable(std::vector<std::string> lead_columns) : lead_columns_(std::move(lead_columns)) {}

void ColumnTable::resume_from(const std::string& path, int step) {
  const CsvRows old = read_rows_before(path, step);
  const std::size_t lead = lead_columns_.size();
  if (old.columns.size() < lead || !std::equal(lead_columns_.begin(), lead_columns_.end(), old.columns.begin()))
    return;
  columns_.assign(old.columns.begin() + long(lead), old.columns.end());
  rows_.clear();
  for (const auto& fields : old.rows) {
    Row r;
    for (std::size_t c = 0; c < lead && c < fields.size(); ++c) r.lead += (c ? "," : "") + fields[c];
    for (std::size_t c = lead; c < fields.size(); ++c)
      r.values.push_back(fields[c].empty() ? std::numeric_limits<double>::quiet_NaN()
                                           : std::strtod(fields[c].c_str(), nullptr));
    rows_.push_back(std::move(r));
  }
}

void ColumnTable::begin_row(std::string lead) { rows_.push_back(Row{std::move(lead), {}}); }

void ColumnTable::put(const std::string& name, double value) {
  Row& row = rows_.back();
  const auto it = std::find(columns_.begin(), columns_.end(), name);
  const std::size_t c = std::size_t(it - columns_.begin());
  if (it == columns_.end()) columns_.push_back(name);
  if (row.values.size() <= c) row.values.resize(c + 1, std::numeric_limits<double>::quiet_NaN());
  row.values[c] = value;
}

std::string ColumnTable::text() const {
  std::string text;
  for (std::size_t c = 0; c < lead_columns_.size(); ++c) text += (c ? "," : "") + lead_columns_[c];
  for (const auto& c : columns_) text += "," + c;
  text += "\n";
  for (const Row& r : rows_) {
    text += r.lead;
    for (std::size_t c = 0; c < columns_.size(); ++c)
      text += "," + (c < r.values.size() && !std::isnan(r.values[c]) ? format_double(r.values[c]) : std::string());
    text += "\n";
  }
  return text;
}

}  // namespace tendril
