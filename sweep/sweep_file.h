#pragma once
// A sweep file: one base world and the overrides that make its runs. Read strictly, like a
// world file: unknown keys, wrong kinds and bad numbers are SpecErrors with file:line:col.
//
//   world: ../worlds/paper/static_c.yaml   # required, relative to the sweep file
//   seed: 7                                # master seed of draws and replicate seeds (default 1)
//   replicates: 3                          # runs per point with derived noise.seed (optional)
//   render: false                          # frames, video and plots per run (default false)
//   set: {mission.duration: 40}            # fixed overrides of every run
//   grid:                                  # cartesian product, the first key varying slowest
//     controller.mpc.horizon: [10, 15]
//   zip:                                   # lists of equal length taken together
//     current.velocity: [[0.1, 0, 0], [0, 0.1, 0]]
//   random:
//     samples: 50                          # draws per grid/zip point (the same 50 for each)
//     draw:
//       obstacles[0].cylinder.position[0]: {uniform: [38, 40]}
//       current.velocity[1]: {normal: {mean: 0, std: 0.1, min: -0.3, max: 0.3}}
//       controller.kind: {choice: [mpc, gp_mpc]}
//
// Keys are `--set` key paths of the base world; values are YAML. Which keys the world has and
// which values it accepts is checked against the base world itself (sweep/expansion.h).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/spec/load_world.h"

namespace auvsim {

// One value as YAML text that `--set key=<text>` reads back to the value written.
struct SweepValue {
  std::string yaml;
  SourceLocation location;
};

// A key with its values: one for `set`, a list for `grid` and `zip`.
struct SweepAxis {
  std::string key;
  SourceLocation location;  // of the key in the sweep file
  std::vector<SweepValue> values;
};

struct SweepDraw {
  enum class Kind { kUniform, kNormal, kChoice };
  std::string key;
  SourceLocation location;
  Kind kind = Kind::kUniform;
  double low = 0.0, high = 0.0;      // uniform [low, high)
  double mean = 0.0, std_dev = 0.0;  // normal
  std::optional<double> min, max;    // normal truncated to [min, max] by redrawing
  std::vector<SweepValue> choices;   // choice: each equally likely
};

struct SweepSpec {
  std::filesystem::path file;   // the sweep file as given
  std::filesystem::path world;  // resolved against the sweep file's folder
  SourceLocation world_location;
  std::uint64_t seed = 1;
  int replicates = 0;  // 0: no noise.seed override (the world's own seed)
  SourceLocation replicates_location;
  bool render = false;
  std::vector<SweepAxis> set;
  std::vector<SweepAxis> grid;
  std::vector<SweepAxis> zip;
  int samples = 0;  // random samples per point; 0 without `random`
  std::vector<SweepDraw> draws;
};

SweepSpec ReadSweepFile(const std::filesystem::path& file);
// The same for in-memory text (tests); `world` resolves against `base_dir`.
SweepSpec ReadSweepString(std::string_view text, const std::string& display_name,
                          const std::filesystem::path& base_dir);

// A ConfigNode written back as YAML text (flow style) that parses to the same node.
std::string NodeToYaml(const ConfigNode& node);

}  // namespace auvsim
