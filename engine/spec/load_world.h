#pragma once
// Loading a world file: YAML text -> merged config tree (includes, --set overrides) -> strict
// read into WorldSpec -> semantic validation. Every error is a SpecError whose message is
// "file:line:col: key.path: expected ..., got ..." so users can jump straight to the mistake.

#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "engine/spec/world_spec.h"

namespace auvsim {

struct ConfigNode;

struct SourceLocation {
  std::string file;  // world file path as given, or "<command line>" for --set
  int line = 0;      // 1-based
  int column = 0;    // 1-based
};

// Where each dotted key path ("obstacles[2].ellipsoid.radii") was written.
class SourceMap {
 public:
  void Set(const std::string& path, SourceLocation location);
  // The location of `path`, or of its nearest recorded ancestor, or of the file itself.
  SourceLocation Find(const std::string& path) const;

 private:
  std::map<std::string, SourceLocation> locations_;
  std::string root_file_;
};

class SpecError : public std::runtime_error {
 public:
  SpecError(const SourceLocation& where, const std::string& key_path, const std::string& message);
  const SourceLocation& where() const { return where_; }
  const std::string& key_path() const { return key_path_; }

 private:
  SourceLocation where_;
  std::string key_path_;
};

struct LoadedWorld {
  WorldSpec spec;
  SourceMap locations;
  std::filesystem::path file;
};

// `overrides` are "dotted.key.path=value" strings; the value is parsed as YAML.
LoadedWorld LoadWorldFile(const std::filesystem::path& file,
                          const std::vector<std::string>& overrides = {});
// Same for in-memory text (tests, fuzzing); includes resolve relative to `base_dir`.
LoadedWorld LoadWorldString(std::string_view yaml, const std::string& display_name,
                            const std::vector<std::string>& overrides = {},
                            const std::filesystem::path& base_dir = ".");

// A world file parsed once (includes resolved, nothing read yet), from which worlds with
// different overrides are loaded without re-reading or re-parsing the files: a sweep validates
// every run's overrides against its base world this way before anything runs.
class WorldTemplate {
 public:
  static WorldTemplate FromFile(const std::filesystem::path& file);
  // Same result as LoadWorldFile(file, overrides), throwing the same SpecError.
  LoadedWorld Load(const std::vector<std::string>& overrides) const;
  const std::filesystem::path& file() const { return file_; }

 private:
  WorldTemplate() = default;
  std::shared_ptr<const ConfigNode> root_;  // shared: copies of a template are cheap
  std::filesystem::path file_;
};

// The fully resolved world (every default filled in) as YAML that loads back to the same spec.
std::string WriteWorldYaml(const WorldSpec& spec);

}  // namespace auvsim
