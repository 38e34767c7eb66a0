#pragma once
// A sweep file expanded into its runs. The order is fixed: grid points (first key slowest),
// then zip rows, then random samples, then replicates. Random sample i draws every key from its
// own stream seeded by (master seed, i, key index), so the expansion is reproducible, the same
// samples meet every grid point (paired comparisons) and adding a draw does not move the others.
// Replicate r sets noise.seed to a seed derived from (master seed, r), the same at every point.

#include <cstdint>
#include <string>
#include <vector>

#include "sweep/sweep_file.h"

namespace auvsim {

struct Manifest {
  std::vector<std::string> keys;  // override keys, one column each
  struct Run {
    std::string id;                   // zero-padded index, the run's folder name
    std::vector<std::string> values;  // YAML text per key
  };
  std::vector<Run> runs;

  // "key=value" strings of run `index`, as `auvsim run --set` takes them.
  std::vector<std::string> Overrides(size_t index) const;
};

Manifest ExpandSweep(const SweepSpec& spec);

// Loads the base world once and every run's world from it: a key the world does not have or a
// value it rejects is a SpecError at the sweep file entry that set it, quoting the world's own
// message. Nothing runs before this passes.
void ValidateAgainstWorld(const SweepSpec& spec, const Manifest& manifest);

// The noise.seed of replicate `replicate` under `master_seed` (a 32-bit seed).
std::uint32_t ReplicateSeed(std::uint64_t master_seed, int replicate);

}  // namespace auvsim
