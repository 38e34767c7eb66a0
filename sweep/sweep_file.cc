#include "sweep/sweep_file.h"

#include <cmath>
#include <set>

#include "engine/spec/config_tree.h"
#include "engine/spec/include_resolver.h"
#include "engine/spec/key_suggestion.h"
#include "engine/spec/scalar_parse.h"
#include "engine/spec/yaml_parse.h"

namespace auvsim {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const ConfigNode& node, const std::string& key, const std::string& what) {
  throw SpecError(node.location, key, "expected " + what + ", got " + DescribeNode(node));
}

void Check(const std::string& error, const ConfigNode& node, const std::string& key) {
  if (!error.empty()) throw SpecError(node.location, key, error);
}

double Number(const ConfigNode& node, const std::string& key) {
  double value = 0.0;
  Check(ParseDouble(node, false, &value), node, key);
  return value;
}

const ConfigNode& MapOf(const ConfigNode& node, const std::string& key, const std::string& what) {
  if (!node.IsMap()) Fail(node, key, what);
  return node;
}

// Every key of `map` must be one of `known`.
void CheckKeys(const ConfigNode& map, const std::string& prefix,
               const std::vector<std::string_view>& known) {
  for (const ConfigEntry& entry : map.entries) {
    bool found = false;
    for (std::string_view k : known) found = found || k == entry.key;
    if (!found) {
      throw SpecError(entry.key_location, prefix.empty() ? entry.key : prefix + "." + entry.key,
                      "unknown key '" + entry.key + "' (expected one of " + JoinWords(known) + ")" +
                          DidYouMean(entry.key, known));
    }
  }
}

// Plain scalars that mean the same alone and inside a flow collection.
bool IsSafePlain(const std::string& text) {
  if (text.empty()) return false;
  for (char c : text) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' ||
                    c == '-' || c == '+' || c == '~';
    if (!ok) return false;
  }
  return true;
}

std::string SingleQuoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += '\'';
    out += c;
  }
  out += '\'';
  return out;
}

std::string KeyText(const std::string& key) { return IsSafePlain(key) ? key : SingleQuoted(key); }

SweepValue ValueOf(const ConfigNode& node) { return {NodeToYaml(node), node.location}; }

std::vector<SweepAxis> ReadAxes(const ConfigNode& section, const std::string& name, bool lists) {
  MapOf(section, name, "a map of override keys");
  std::vector<SweepAxis> axes;
  for (const ConfigEntry& entry : section.entries) {
    const std::string key = name + "." + entry.key;
    SweepAxis axis{entry.key, entry.key_location, {}};
    if (!lists) {
      axis.values.push_back(ValueOf(entry.value));
    } else {
      if (!entry.value.IsList()) Fail(entry.value, key, "a list of values");
      if (entry.value.items.empty()) Fail(entry.value, key, "a non-empty list of values");
      for (const ConfigNode& item : entry.value.items) axis.values.push_back(ValueOf(item));
    }
    axes.push_back(std::move(axis));
  }
  return axes;
}

SweepDraw ReadDraw(const ConfigEntry& entry) {
  const std::string key = "random.draw." + entry.key;
  SweepDraw draw;
  draw.key = entry.key;
  draw.location = entry.key_location;
  const ConfigNode& spec = entry.value;
  if (!spec.IsMap() || spec.entries.size() != 1) {
    Fail(spec, key, "one of {uniform: [low, high]}, {normal: {mean, std}}, {choice: [...]}");
  }
  CheckKeys(spec, key, {"uniform", "normal", "choice"});
  const ConfigEntry& kind = spec.entries[0];
  const ConfigNode& args = kind.value;
  const std::string arg_key = key + "." + kind.key;
  if (kind.key == "uniform") {
    draw.kind = SweepDraw::Kind::kUniform;
    if (!args.IsList() || args.items.size() != 2) Fail(args, arg_key, "a list [low, high]");
    draw.low = Number(args.items[0], arg_key + "[0]");
    draw.high = Number(args.items[1], arg_key + "[1]");
    if (!(draw.low < draw.high)) {
      throw SpecError(args.location, arg_key,
                      "expected low < high, got [" + FormatDouble(draw.low) + ", " +
                          FormatDouble(draw.high) + "]");
    }
  } else if (kind.key == "normal") {
    draw.kind = SweepDraw::Kind::kNormal;
    MapOf(args, arg_key, "a map {mean, std, min, max}");
    CheckKeys(args, arg_key, {"mean", "std", "min", "max"});
    const ConfigEntry* mean = args.Find("mean");
    const ConfigEntry* std_dev = args.Find("std");
    if (!mean || !std_dev) Fail(args, arg_key, "both mean and std");
    draw.mean = Number(mean->value, arg_key + ".mean");
    draw.std_dev = Number(std_dev->value, arg_key + ".std");
    if (!(draw.std_dev > 0)) Fail(std_dev->value, arg_key + ".std", "a positive number");
    if (const ConfigEntry* e = args.Find("min")) draw.min = Number(e->value, arg_key + ".min");
    if (const ConfigEntry* e = args.Find("max")) draw.max = Number(e->value, arg_key + ".max");
    if (draw.min && draw.max && !(*draw.min < *draw.max)) {
      throw SpecError(args.location, arg_key,
                      "expected min < max, got min " + FormatDouble(*draw.min) + ", max " +
                          FormatDouble(*draw.max));
    }
  } else {
    draw.kind = SweepDraw::Kind::kChoice;
    if (!args.IsList() || args.items.empty()) Fail(args, arg_key, "a non-empty list of values");
    for (const ConfigNode& item : args.items) draw.choices.push_back(ValueOf(item));
  }
  return draw;
}

SweepSpec ReadSweep(std::string_view text, const std::string& display_name, const fs::path& file,
                    const fs::path& base_dir) {
  const ConfigNode root = ParseYaml(text, {display_name});
  if (!root.IsMap()) Fail(root, "", "a map of sweep keys (world, grid, zip, random, ...)");
  CheckKeys(root, "", {"world", "seed", "replicates", "render", "set", "grid", "zip", "random"});

  SweepSpec spec;
  spec.file = file;
  const ConfigEntry* world = root.Find("world");
  if (!world) throw SpecError(root.location, "world", "expected the base world file, got none");
  std::string world_path;
  Check(ParseString(world->value, &world_path), world->value, "world");
  spec.world = base_dir / world_path;
  spec.world_location = world->value.location;
  if (const ConfigEntry* e = root.Find("seed")) {
    std::int64_t seed = 0;
    Check(ParseInteger(e->value, 0, INT64_MAX, &seed), e->value, "seed");
    spec.seed = static_cast<std::uint64_t>(seed);
  }
  if (const ConfigEntry* e = root.Find("replicates")) {
    std::int64_t replicates = 0;
    Check(ParseInteger(e->value, 1, 1000000, &replicates), e->value, "replicates");
    spec.replicates = static_cast<int>(replicates);
    spec.replicates_location = e->key_location;
  }
  if (const ConfigEntry* e = root.Find("render")) {
    Check(ParseBool(e->value, &spec.render), e->value, "render");
  }
  if (const ConfigEntry* e = root.Find("set")) spec.set = ReadAxes(e->value, "set", false);
  if (const ConfigEntry* e = root.Find("grid")) spec.grid = ReadAxes(e->value, "grid", true);
  if (const ConfigEntry* e = root.Find("zip")) {
    spec.zip = ReadAxes(e->value, "zip", true);
    for (const SweepAxis& axis : spec.zip) {
      if (axis.values.size() != spec.zip.front().values.size()) {
        throw SpecError(axis.location, "zip." + axis.key,
                        "expected " + std::to_string(spec.zip.front().values.size()) +
                            " values like zip." + spec.zip.front().key + ", got " +
                            std::to_string(axis.values.size()));
      }
    }
  }
  if (const ConfigEntry* e = root.Find("random")) {
    const ConfigNode& random = MapOf(e->value, "random", "a map {samples, draw}");
    CheckKeys(random, "random", {"samples", "draw"});
    const ConfigEntry* samples = random.Find("samples");
    const ConfigEntry* draws = random.Find("draw");
    if (!samples || !draws) Fail(random, "random", "both samples and draw");
    std::int64_t count = 0;
    Check(ParseInteger(samples->value, 1, 10000000, &count), samples->value, "random.samples");
    spec.samples = static_cast<int>(count);
    MapOf(draws->value, "random.draw", "a map of override keys to draws");
    if (draws->value.entries.empty()) Fail(draws->value, "random.draw", "at least one draw");
    for (const ConfigEntry& entry : draws->value.entries) spec.draws.push_back(ReadDraw(entry));
  }

  // A key set twice would silently let one section win over the other.
  std::set<std::string> seen;
  auto claim = [&](const std::string& key, const SourceLocation& where) {
    if (!seen.insert(key).second) {
      throw SpecError(where, key, "expected each override key once, got it a second time");
    }
  };
  for (const auto* axes : {&spec.set, &spec.grid, &spec.zip}) {
    for (const SweepAxis& axis : *axes) claim(axis.key, axis.location);
  }
  for (const SweepDraw& draw : spec.draws) claim(draw.key, draw.location);
  if (spec.replicates > 0) claim("noise.seed", spec.replicates_location);
  return spec;
}

}  // namespace

std::string NodeToYaml(const ConfigNode& node) {
  switch (node.kind) {
    case ConfigNode::Kind::kNull:
      return "null";
    case ConfigNode::Kind::kScalar:
      return !node.quoted && IsSafePlain(node.text) ? node.text : SingleQuoted(node.text);
    case ConfigNode::Kind::kList: {
      std::string out = "[";
      for (size_t i = 0; i < node.items.size(); ++i) {
        if (i > 0) out += ", ";
        out += NodeToYaml(node.items[i]);
      }
      return out + "]";
    }
    case ConfigNode::Kind::kMap: {
      std::string out = "{";
      for (size_t i = 0; i < node.entries.size(); ++i) {
        if (i > 0) out += ", ";
        out += KeyText(node.entries[i].key) + ": " + NodeToYaml(node.entries[i].value);
      }
      return out + "}";
    }
  }
  return "null";
}

SweepSpec ReadSweepFile(const fs::path& file) {
  const std::string text = ReadTextFile(file, {file.string(), 0, 0}, "", "a readable sweep file");
  return ReadSweep(text, file.string(), file, file.parent_path());
}

SweepSpec ReadSweepString(std::string_view text, const std::string& display_name,
                          const fs::path& base_dir) {
  return ReadSweep(text, display_name, base_dir / display_name, base_dir);
}

}  // namespace auvsim
