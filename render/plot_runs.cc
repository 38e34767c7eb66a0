// `auvsim plot RUNDIR...`: the file-loading front end of the plots (kept apart from plots.cc so
// the PLplot file has no world-loading dependency).

#include <map>

#include "engine/record/run_schema.h"
#include "engine/spec/load_world.h"
#include "engine/world/world.h"
#include "render/plots.h"

namespace auvsim {

std::vector<std::filesystem::path> PlotRuns(const std::vector<std::filesystem::path>& run_dirs,
                                            const std::filesystem::path& out_dir) {
  if (run_dirs.empty()) throw std::invalid_argument("plot: no run directories given");
  std::vector<RunRecord> records;
  std::vector<World> worlds;
  std::vector<std::string> labels;
  std::map<std::string, int> label_uses;
  for (const std::filesystem::path& dir : run_dirs) {
    records.push_back(ReadRunRecord(dir));
    worlds.push_back(CompileWorld(LoadWorldFile(dir / run_schema::kResolvedWorldFile)));
    std::string label = std::filesystem::absolute(dir).lexically_normal().filename().string();
    if (label.empty()) label = std::filesystem::absolute(dir).parent_path().filename().string();
    if (const int uses = label_uses[label]++; uses > 0)
      label.append("_").append(std::to_string(uses + 1));
    labels.push_back(label);
  }
  std::vector<std::filesystem::path> written;
  std::vector<PlotRun> runs;
  for (size_t i = 0; i < records.size(); ++i) {
    const auto files = WriteRunPlots(records[i], worlds[i], out_dir / labels[i]);
    written.insert(written.end(), files.begin(), files.end());
    runs.push_back({labels[i], &records[i], &worlds[i]});
  }
  if (runs.size() >= 2) {
    const auto files = WriteComparisonPlots(runs, out_dir);
    written.insert(written.end(), files.begin(), files.end());
  }
  return written;
}

}  // namespace auvsim
