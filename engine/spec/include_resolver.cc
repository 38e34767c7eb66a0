#include "engine/spec/include_resolver.h"

#include <fstream>
#include <sstream>
#include <system_error>

#include "engine/spec/scalar_parse.h"
#include "engine/spec/yaml_parse.h"

namespace auvsim {
namespace {

namespace fs = std::filesystem;

struct IncludeEntry {
  std::string path;  // as written
  SourceLocation where;
  std::string key_path;  // include or include[i]
};

// Normalises `include: a.yaml` and `include: [a.yaml, b.yaml]` to a list of scalars.
std::vector<IncludeEntry> TakeIncludeList(ConfigEntry* entry) {
  ConfigNode& value = entry->value;
  if (value.IsScalar()) {
    ConfigNode item = value;
    value = ConfigNode{};
    value.kind = ConfigNode::Kind::kList;
    value.location = item.location;
    value.items.push_back(std::move(item));
    return {{value.items[0].text, value.items[0].location, "include"}};
  }
  if (!value.IsList()) {
    throw SpecError(value.location, "include",
                    "expected a file path or a list of file paths, got " + DescribeNode(value));
  }
  std::vector<IncludeEntry> list;
  for (size_t i = 0; i < value.items.size(); ++i) {
    const ConfigNode& item = value.items[i];
    const std::string key_path = "include[" + std::to_string(i) + "]";
    if (!item.IsScalar() || item.text.empty()) {
      throw SpecError(item.location, key_path, "expected a file path, got " + DescribeNode(item));
    }
    list.push_back({item.text, item.location, key_path});
  }
  return list;
}

std::string DescribeChain(const std::vector<fs::path>& stack, const fs::path& again) {
  std::string chain;
  for (const fs::path& p : stack) chain += p.filename().string() + " -> ";
  return chain + again.filename().string();
}

class Resolver {
 public:
  // Merges the includes of `root` under it; `root` is the text of `canonical`.
  void Resolve(ConfigNode* root, const fs::path& canonical, const fs::path& dir) {
    ConfigEntry* include = root->IsMap() ? root->Find("include") : nullptr;
    if (!include) return;
    const std::vector<IncludeEntry> entries = TakeIncludeList(include);
    stack_.push_back(canonical);
    ConfigNode merged;
    merged.kind = ConfigNode::Kind::kMap;
    merged.location = root->location;
    for (const IncludeEntry& entry : entries) {
      const fs::path resolved = (dir / entry.path).lexically_normal();
      std::error_code ec;
      fs::path canonical_child = fs::weakly_canonical(resolved, ec);
      if (ec) canonical_child = fs::absolute(resolved);
      for (const fs::path& open : stack_) {
        if (open == canonical_child) {
          throw SpecError(entry.where, entry.key_path,
                          "expected an include that does not lead back to itself, got '" +
                              entry.path + "' (cycle: " + DescribeChain(stack_, canonical_child) +
                              ")");
        }
      }
      const std::string text =
          ReadTextFile(resolved, entry.where, entry.key_path, "a readable YAML file to include");
      ConfigNode child = ParseYaml(text, {resolved.string()});
      if (!child.IsMap()) {
        throw SpecError(
            child.location, "",
            "expected a map of world keys in an included file, got " + DescribeNode(child));
      }
      Resolve(&child, canonical_child, resolved.parent_path());
      std::erase_if(child.entries, [](const ConfigEntry& e) { return e.key == "include"; });
      MergeInto(&merged, std::move(child));
    }
    stack_.pop_back();
    // The including file's own include list stays (it is what WorldSpec::include records).
    MergeInto(&merged, std::move(*root));
    *root = std::move(merged);
  }

 private:
  std::vector<fs::path> stack_;
};

}  // namespace

// World files are hand-written text; anything this large is a mistake (or an attack).
constexpr std::uintmax_t kMaxWorldFileBytes = 16u << 20;

std::string ReadTextFile(const fs::path& file, const SourceLocation& where,
                         const std::string& key_path, const std::string& what) {
  std::error_code ec;
  const bool exists = fs::exists(file, ec);
  std::string reason;
  if (!exists) {
    reason = "not found";
  } else if (fs::is_directory(file, ec)) {
    reason = "a directory";
  } else if (!fs::is_regular_file(file, ec)) {
    reason = "not a regular file";  // a device or FIFO could block or never end
  } else if (fs::file_size(file, ec) > kMaxWorldFileBytes) {
    reason = "larger than " + std::to_string(kMaxWorldFileBytes >> 20) + " MiB";
  } else {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    if (in && (text << in.rdbuf(), !in.bad())) return text.str();
    reason = "cannot be read";
  }
  throw SpecError(where, key_path,
                  "expected " + what + ", got '" + file.string() + "' (" + reason + ")");
}

void ResolveIncludes(ConfigNode* root, const fs::path& file, const fs::path& dir) {
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(file, ec);
  if (ec) canonical = fs::absolute(file);
  Resolver().Resolve(root, canonical, dir);
}

}  // namespace auvsim
