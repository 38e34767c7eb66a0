#pragma once
// trajectory.csv while the run goes: rows kept in memory (for expectations and the summary)
// and streamed to the atomic file in large chunks.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "engine/run/atomic_file.h"

namespace auvsim {

class TrajectoryRecorder {
 public:
  TrajectoryRecorder(std::vector<std::string> columns, const std::filesystem::path& file);

  void Append(const double* row);
  // Index of a column, or -1.
  int Column(std::string_view name) const;
  size_t rows() const { return values_.size() / columns_.size(); }
  double At(size_t row, int column) const { return values_[row * columns_.size() + column]; }
  const std::vector<std::string>& columns() const { return columns_; }
  void Commit();

 private:
  std::vector<std::string> columns_;
  std::vector<double> values_;
  std::string pending_;
  AtomicFile file_;
};

}  // namespace auvsim
