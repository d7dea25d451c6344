#pragma once
// A CSV time series whose value columns appear as they are first reported: a row is a fixed
// lead (e.g. "step,t,dt,newton_iterations", written as given) and named values; a name seen for
// the first time adds a column, and rows that did not report a column leave its cell empty.
// A resumed run starts from the rows an earlier run wrote before its first step.
#include <string>
#include <vector>

namespace tendril {

class ColumnTable {
 public:
  // `lead_columns`: the names of the fixed columns every row starts with.
  explicit ColumnTable(std::vector<std::string> lead_columns);

  // Takes the rows of the CSV file at `path` before `step` when its lead columns are these
  // (a resumed run keeps the history); otherwise the table stays empty.
  void resume_from(const std::string& path, int step);

  // Starts a row with its lead fields, already formatted and joined by commas.
  void begin_row(std::string lead);
  // Sets `name` in the row begun last (adding the column when it is new).
  void put(const std::string& name, double value);

  // The whole table as CSV text (header line, then every row).
  std::string text() const;

 private:
  struct Row {
    std::string lead;
    std::vector<double> values;  // by column; NaN: not reported in this row
  };
  std::vector<std::string> lead_columns_;
  std::vector<std::string> columns_;
  std::vector<Row> rows_;
};

}  // namespace tendril
