#pragma once
// trajectory.csv in memory while a run goes: one row of doubles per output time, columns from
// engine/record/run_schema.h. Expectations, the Python API and the run-folder writer read it.

#include <string>
#include <string_view>
#include <vector>

namespace auvsim {

class TrajectoryTable {
 public:
  explicit TrajectoryTable(std::vector<std::string> columns);

  void Append(const double* row);
  void Set(size_t row, int column, double value) {
    values_[row * columns_.size() + column] = value;
  }
  // Index of a column, or -1.
  int Column(std::string_view name) const;
  size_t rows() const { return values_.size() / columns_.size(); }
  double At(size_t row, int column) const { return values_[row * columns_.size() + column]; }
  const double* Row(size_t row) const { return values_.data() + row * columns_.size(); }
  const std::vector<std::string>& columns() const { return columns_; }
  // The whole table as CSV text (header row, then shortest round-trip numbers).
  std::string ToCsv() const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> values_;
};

}  // namespace auvsim
