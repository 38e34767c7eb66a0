#include "sweep/expansion.h"

#include <cmath>

#include "engine/spec/scalar_parse.h"

namespace auvsim {
namespace {

// SplitMix64 (docs/references.md#splitmix): a portable generator whose outputs are the same on
// every platform and standard library, unlike std::*_distribution.
std::uint64_t Mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

class Stream {
 public:
  explicit Stream(std::uint64_t seed) : state_(seed) {}
  // Uniform in [0, 1) with 53 random bits.
  double Uniform() {
    state_ += 0x9e3779b97f4a7c15ULL;
    return static_cast<double>(Mix(state_) >> 11) * 0x1.0p-53;
  }
  // Box-Muller; 1 - u keeps the logarithm's argument in (0, 1].
  double Normal() {
    const double u1 = 1.0 - Uniform();
    const double u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

 private:
  std::uint64_t state_;
};

std::string Draw(const SweepDraw& draw, Stream* stream) {
  switch (draw.kind) {
    case SweepDraw::Kind::kUniform:
      return FormatDouble(draw.low + (draw.high - draw.low) * stream->Uniform());
    case SweepDraw::Kind::kNormal:
      for (int attempt = 0; attempt < 1000; ++attempt) {
        const double value = draw.mean + draw.std_dev * stream->Normal();
        if ((!draw.min || value >= *draw.min) && (!draw.max || value <= *draw.max)) {
          return FormatDouble(value);
        }
      }
      throw SpecError(draw.location, "random.draw." + draw.key,
                      "expected [min, max] to hold some of the normal's mass, got no value "
                      "inside in 1000 draws");
    case SweepDraw::Kind::kChoice: {
      const size_t n = draw.choices.size();
      const size_t index = std::min(n - 1, static_cast<size_t>(stream->Uniform() * n));
      return draw.choices[index].yaml;
    }
  }
  return {};
}

std::string RunId(size_t index, size_t count) {
  size_t width = 4;
  for (size_t n = count > 0 ? count - 1 : 0; n >= 10000; n /= 10) ++width;
  std::string id = std::to_string(index);
  return std::string(width > id.size() ? width - id.size() : 0, '0') + id;
}

// The manifest's columns in order, each with where the sweep file wrote it: the fixed
// overrides, the grid, the zip, the draws, then the replicates' noise.seed.
std::vector<std::pair<std::string, SourceLocation>> Columns(const SweepSpec& spec) {
  std::vector<std::pair<std::string, SourceLocation>> columns;
  for (const auto* axes : {&spec.set, &spec.grid, &spec.zip}) {
    for (const SweepAxis& a : *axes) columns.push_back({a.key, a.location});
  }
  for (const SweepDraw& d : spec.draws) columns.push_back({d.key, d.location});
  if (spec.replicates > 0) columns.push_back({"noise.seed", spec.replicates_location});
  return columns;
}

}  // namespace

std::uint32_t ReplicateSeed(std::uint64_t master_seed, int replicate) {
  return static_cast<std::uint32_t>(Mix(Mix(master_seed) ^ Mix(0x5eed0000ULL + replicate)) >> 32);
}

std::vector<std::string> Manifest::Overrides(size_t index) const {
  std::vector<std::string> out;
  out.reserve(keys.size());
  for (size_t k = 0; k < keys.size(); ++k) out.push_back(keys[k] + "=" + runs[index].values[k]);
  return out;
}

Manifest ExpandSweep(const SweepSpec& spec) {
  Manifest m;
  for (const auto& [key, location] : Columns(spec)) m.keys.push_back(key);

  size_t grid_points = 1;
  for (const SweepAxis& a : spec.grid) grid_points *= a.values.size();
  const size_t zip_rows = spec.zip.empty() ? 1 : spec.zip.front().values.size();
  const size_t samples = spec.samples > 0 ? static_cast<size_t>(spec.samples) : 1;
  const size_t replicates = spec.replicates > 0 ? static_cast<size_t>(spec.replicates) : 1;

  // Samples are drawn once and shared by every point.
  std::vector<std::vector<std::string>> drawn(samples);
  for (size_t s = 0; s < samples && !spec.draws.empty(); ++s) {
    for (size_t d = 0; d < spec.draws.size(); ++d) {
      Stream stream(Mix(Mix(Mix(spec.seed) ^ s) ^ (d + 1) * 0x100000001b3ULL));
      drawn[s].push_back(Draw(spec.draws[d], &stream));
    }
  }

  const size_t count = grid_points * zip_rows * samples * replicates;
  m.runs.reserve(count);
  std::vector<std::string> values;
  std::vector<std::string> grid_values(spec.grid.size());
  for (size_t g = 0; g < grid_points; ++g) {
    size_t rest = g;  // mixed-radix digits of g, the last grid key fastest
    for (size_t k = spec.grid.size(); k-- > 0;) {
      grid_values[k] = spec.grid[k].values[rest % spec.grid[k].values.size()].yaml;
      rest /= spec.grid[k].values.size();
    }
    for (size_t z = 0; z < zip_rows; ++z) {
      for (size_t s = 0; s < samples; ++s) {
        for (size_t r = 0; r < replicates; ++r) {
          values.clear();
          for (const SweepAxis& a : spec.set) values.push_back(a.values[0].yaml);
          values.insert(values.end(), grid_values.begin(), grid_values.end());
          for (const SweepAxis& a : spec.zip) values.push_back(a.values[z].yaml);
          values.insert(values.end(), drawn[s].begin(), drawn[s].end());
          if (spec.replicates > 0) {
            values.push_back(std::to_string(ReplicateSeed(spec.seed, static_cast<int>(r))));
          }
          m.runs.push_back({RunId(m.runs.size(), count), values});
        }
      }
    }
  }
  return m;
}

void ValidateAgainstWorld(const SweepSpec& spec, const Manifest& manifest) {
  WorldTemplate world = [&] {
    try {
      return WorldTemplate::FromFile(spec.world);
    } catch (const SpecError& e) {
      throw SpecError(spec.world_location, "world", std::string("base world: ") + e.what());
    }
  }();
  // Where each manifest column was written, to point the user at it.
  std::vector<SourceLocation> where;
  for (const auto& [key, location] : Columns(spec)) where.push_back(location);

  for (size_t i = 0; i < manifest.runs.size(); ++i) {
    const std::vector<std::string> overrides = manifest.Overrides(i);
    try {
      world.Load(overrides);
    } catch (const SpecError& e) {
      // The override whose key is the longest prefix of the failing world key set it; an
      // error elsewhere (a check across keys) points at the base world entry.
      size_t best = manifest.keys.size();
      size_t best_length = 0;
      for (size_t k = 0; k < manifest.keys.size(); ++k) {
        const std::string& key = manifest.keys[k];
        // The failing path lies inside the override (or the override inside it, as when
        // `velocity[0]` creates a one-element list).
        auto within = [](const std::string& inner, const std::string& outer) {
          return inner.compare(0, outer.size(), outer) == 0 &&
                 (inner.size() == outer.size() || inner[outer.size()] == '.' ||
                  inner[outer.size()] == '[');
        };
        const bool prefix = within(e.key_path(), key) || within(key, e.key_path());
        if (prefix && key.size() >= best_length) {
          best = k;
          best_length = key.size();
        }
      }
      const SourceLocation at = best < where.size() ? where[best] : spec.world_location;
      const std::string key = best < where.size() ? manifest.keys[best] : "world";
      std::string run_overrides;
      for (const std::string& o : overrides)
        run_overrides += (run_overrides.empty() ? "" : " ") + o;
      throw SpecError(at, key,
                      "run " + manifest.runs[i].id + " (" + run_overrides +
                          ") is not a valid world: " + e.what());
    }
  }
}

}  // namespace auvsim
