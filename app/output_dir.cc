#include "app/output_dir.h"

#include <stdexcept>
#include <string>
#include <system_error>

#include "engine/record/atomic_file.h"
#include "engine/record/run_schema.h"

namespace auvsim {

void PrepareOutputDirectory(const std::filesystem::path& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error || !std::filesystem::is_directory(dir)) {
    throw std::runtime_error("cannot create output folder " + dir.string() + ": " +
                             (error ? error.message() : "not a directory"));
  }
  try {
    // A probe of realistic size catches a full disk as well as a read-only folder.
    AtomicFile probe(dir / ".auvsim-write-probe");
    probe.Write(std::string(1 << 16, ' '));
    probe.Commit();
  } catch (const std::exception& e) {
    throw std::runtime_error("output folder " + dir.string() + " is not writable (" + e.what() +
                             ")");
  }
  std::filesystem::remove(dir / ".auvsim-write-probe", error);
  for (std::string_view name :
       {run_schema::kTrajectoryFile, run_schema::kPlanFile, run_schema::kConstraintsFile,
        run_schema::kObstaclesFile, run_schema::kMetricsFile, run_schema::kLogFile,
        run_schema::kResolvedWorldFile}) {
    std::filesystem::remove(dir / name, error);
  }
  for (std::string_view name : {"frames", "plots", "video.mp4", "report.html"}) {
    std::filesystem::remove_all(dir / name, error);
  }
}

}  // namespace auvsim
