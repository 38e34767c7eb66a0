#include "engine/run/trajectory_recorder.h"

#include "engine/run/csv_writer.h"

namespace auvsim {
namespace {
constexpr size_t kChunkBytes = 1 << 16;
}

TrajectoryRecorder::TrajectoryRecorder(std::vector<std::string> columns,
                                       const std::filesystem::path& file)
    : columns_(std::move(columns)), file_(file) {
  pending_ = CsvHeader(columns_);
}

void TrajectoryRecorder::Append(const double* row) {
  values_.insert(values_.end(), row, row + columns_.size());
  AppendCsvRow(&pending_, row, columns_.size());
  if (pending_.size() >= kChunkBytes) {
    file_.Write(pending_);
    pending_.clear();
  }
}

int TrajectoryRecorder::Column(std::string_view name) const {
  for (size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i] == name) return static_cast<int>(i);
  }
  return -1;
}

void TrajectoryRecorder::Commit() {
  file_.Write(pending_);
  pending_.clear();
  file_.Commit();
}

}  // namespace auvsim
