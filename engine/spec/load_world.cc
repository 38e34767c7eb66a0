#include "engine/spec/load_world.h"

#include "engine/spec/config_tree.h"
#include "engine/spec/include_resolver.h"
#include "engine/spec/overrides.h"
#include "engine/spec/read_archive.h"
#include "engine/spec/scalar_parse.h"
#include "engine/spec/validate.h"
#include "engine/spec/yaml_parse.h"

namespace auvsim {
namespace {

namespace fs = std::filesystem;

// text -> tree with includes resolved.
ConfigNode ParseWorldTree(std::string_view text, const std::string& display_name,
                          const fs::path& file) {
  ConfigNode root = ParseYaml(text, {display_name});
  if (!root.IsMap()) {
    const std::string got = root.IsNull() ? "an empty document" : DescribeNode(root);
    throw SpecError(root.location, "", "expected a map of world keys, got " + got);
  }
  ResolveIncludes(&root, file, file.parent_path());
  return root;
}

// tree + overrides -> strict read -> defaults that depend on the file -> semantic validation.
LoadedWorld LoadFromTree(ConfigNode root, const fs::path& file, const std::string& default_name,
                         const std::vector<std::string>& overrides) {
  for (const std::string& override_text : overrides) ApplyOverride(&root, override_text);

  LoadedWorld loaded;
  loaded.file = file;
  ReadArchive reader(&loaded.locations);
  reader.ReadRoot(root, &loaded.spec);
  if (loaded.spec.name.empty()) loaded.spec.name = default_name;
  ValidateWorld(loaded.spec, loaded.locations);
  return loaded;
}

}  // namespace

LoadedWorld LoadWorldFile(const fs::path& file, const std::vector<std::string>& overrides) {
  return WorldTemplate::FromFile(file).Load(overrides);
}

LoadedWorld LoadWorldString(std::string_view yaml, const std::string& display_name,
                            const std::vector<std::string>& overrides, const fs::path& base_dir) {
  const fs::path file = base_dir / display_name;
  return LoadFromTree(ParseWorldTree(yaml, display_name, file), file, "world", overrides);
}

WorldTemplate WorldTemplate::FromFile(const fs::path& file) {
  const std::string text = ReadTextFile(file, {file.string(), 0, 0}, "", "a readable world file");
  WorldTemplate world;
  world.root_ = std::make_shared<const ConfigNode>(ParseWorldTree(text, file.string(), file));
  world.file_ = file;
  return world;
}

LoadedWorld WorldTemplate::Load(const std::vector<std::string>& overrides) const {
  return LoadFromTree(*root_, file_, file_.stem().string(), overrides);
}

}  // namespace auvsim
