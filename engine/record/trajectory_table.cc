#include "engine/record/trajectory_table.h"

#include "engine/record/csv_writer.h"

namespace auvsim {

TrajectoryTable::TrajectoryTable(std::vector<std::string> columns) : columns_(std::move(columns)) {}

void TrajectoryTable::Append(const double* row) {
  values_.insert(values_.end(), row, row + columns_.size());
}

int TrajectoryTable::Column(std::string_view name) const {
  for (size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i] == name) return static_cast<int>(i);
  }
  return -1;
}

std::string TrajectoryTable::ToCsv() const {
  std::string text = CsvHeader(columns_);
  for (size_t row = 0; row < rows(); ++row) AppendCsvRow(&text, Row(row), columns_.size());
  return text;
}

}  // namespace auvsim
