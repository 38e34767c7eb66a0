#include "engine/spec/yaml_parse.h"

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "engine/spec/scalar_parse.h"

namespace auvsim {
namespace {

// Guards against alias bombs and deeply nested input (fuzzing).
constexpr int kMaxDepth = 200;
constexpr long kMaxNodes = 200'000;

class Converter {
 public:
  explicit Converter(const YamlOrigin& origin) : origin_(origin) {}

  SourceLocation Locate(const YAML::Mark& mark) const {
    if (mark.is_null() || mark.line < 0) return {origin_.file, 0, 0};
    return {origin_.file, mark.line + 1 + origin_.line_offset,
            mark.column + 1 + origin_.column_offset};
  }

  // `fallback` locates null values, whose yaml-cpp mark points past the key.
  ConfigNode Convert(const YAML::Node& node, const SourceLocation& fallback, int depth) {
    if (depth > kMaxDepth) {
      throw SpecError(
          fallback, "",
          "expected nesting at most " + std::to_string(kMaxDepth) + " levels deep, got more");
    }
    if (++node_count_ > kMaxNodes) {
      throw SpecError(fallback, "",
                      "expected at most " + std::to_string(kMaxNodes) +
                          " YAML nodes (after expanding aliases), got more");
    }
    ConfigNode out;
    switch (node.Type()) {
      case YAML::NodeType::Undefined:
      case YAML::NodeType::Null:
        out.kind = ConfigNode::Kind::kNull;
        out.location = fallback;
        return out;
      case YAML::NodeType::Scalar:
        out.kind = ConfigNode::Kind::kScalar;
        out.location = Locate(node.Mark());
        out.text = node.Scalar();
        out.quoted = node.Tag() == "!" || node.Tag() == "tag:yaml.org,2002:str";
        return out;
      case YAML::NodeType::Sequence:
        out.kind = ConfigNode::Kind::kList;
        out.location = Locate(node.Mark());
        for (const YAML::Node& item : node) {
          const SourceLocation at = Locate(item.Mark());
          out.items.push_back(Convert(item, at.line > 0 ? at : out.location, depth + 1));
        }
        return out;
      case YAML::NodeType::Map:
        out.kind = ConfigNode::Kind::kMap;
        out.location = Locate(node.Mark());
        ConvertMap(node, &out, depth);
        return out;
    }
    return out;
  }

 private:
  void ConvertMap(const YAML::Node& node, ConfigNode* out, int depth) {
    std::vector<ConfigNode> merge_sources;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const SourceLocation key_at = Locate(it->first.Mark());
      if (!it->first.IsScalar()) {
        throw SpecError(key_at, "", "expected a plain text key, got a complex key");
      }
      const std::string key = it->first.Scalar();
      ConfigNode value = Convert(it->second, key_at, depth + 1);
      if (key == "<<" && !it->first.Tag().empty() && it->first.Tag() != "!") {
        AddMergeSources(std::move(value), &merge_sources);
        continue;
      }
      if (const ConfigEntry* first = out->Find(key)) {
        throw SpecError(key_at, key,
                        "expected each key once per map, got '" + key + "' again (first at " +
                            FormatLocation(first->key_location) + ")");
      }
      out->entries.push_back({key, key_at, std::move(value)});
    }
    for (ConfigNode& source : merge_sources) {
      for (ConfigEntry& entry : source.entries) {
        if (!out->Find(entry.key)) out->entries.push_back(std::move(entry));
      }
    }
  }

  static void AddMergeSources(ConfigNode value, std::vector<ConfigNode>* sources) {
    if (value.IsMap()) {
      sources->push_back(std::move(value));
      return;
    }
    const ConfigNode* bad = &value;
    if (value.IsList()) {
      bad = nullptr;
      for (const ConfigNode& item : value.items) {
        if (!item.IsMap()) bad = &item;
      }
    }
    if (bad) {
      throw SpecError(bad->location, "<<",
                      "expected a map or a list of maps to merge, got " + DescribeNode(*bad));
    }
    for (ConfigNode& item : value.items) sources->push_back(std::move(item));
  }

  const YamlOrigin& origin_;
  long node_count_ = 0;
};

}  // namespace

ConfigNode ParseYaml(std::string_view text, const YamlOrigin& origin) {
  Converter converter(origin);
  const SourceLocation start{origin.file, 1 + origin.line_offset, 1 + origin.column_offset};
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(std::string(text));
  } catch (const YAML::Exception& e) {
    throw SpecError(converter.Locate(e.mark), "", "expected valid YAML, got " + e.msg);
  }
  if (documents.empty()) {
    ConfigNode empty;
    empty.location = start;
    return empty;
  }
  if (documents.size() > 1) {
    throw SpecError(converter.Locate(documents[1].Mark()), "",
                    "expected one YAML document, got " + std::to_string(documents.size()));
  }
  return converter.Convert(documents[0], start, 0);
}

}  // namespace auvsim
