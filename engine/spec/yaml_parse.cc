#include "engine/spec/yaml_parse.h"

#include <yaml-cpp/eventhandler.h>
#include <cstdio>
#include <optional>
#include <sstream>

#include <string>
#include <vector>

#include <yaml-cpp/eventhandler.h>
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

// Records where documents start and ignores everything else.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// Where a second document starts, if there is one. Parses at most two documents: yaml-cpp 0.7
// reports endless empty documents for some inputs (a stray ',' at the top level, found by the
// fuzzer), so YAML::LoadAll would never return.
std::optional<YAML::Mark> SecondDocumentStart(std::string_view text) {
  std::istringstream in{std::string(text)};
  YAML::Parser parser(in);
  DocumentStarts handler;
  for (int i = 0; i < 2 && parser.HandleNextDocument(handler); ++i) {
  }
  if (handler.starts.size() < 2) return std::nullopt;
  return handler.starts[1];
}

// Length of the UTF-8 sequence starting at text[i], or 0 when it is not valid UTF-8.
size_t Utf8SequenceLength(std::string_view text, size_t i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  size_t length = 0;
  if (lead < 0x80) return 1;
  if (lead >= 0xC2 && lead <= 0xDF)
    length = 2;
  else if (lead >= 0xE0 && lead <= 0xEF)
    length = 3;
  else if (lead >= 0xF0 && lead <= 0xF4)
    length = 4;
  else
    return 0;
  if (i + length > text.size()) return 0;
  for (size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  }
  return length;
}

// World files are UTF-8 text. Control bytes and invalid UTF-8 are refused before yaml-cpp sees
// them: yaml-cpp 0.7 can loop without end on some such inputs (found by the fuzzer).
void RequireText(std::string_view text, const YamlOrigin& origin) {
  int line = 1, column = 1;
  for (size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const size_t length = Utf8SequenceLength(text, i);
    const bool control = c < 0x20 && c != '\n' && c != '\t' && c != '\r';
    if (length == 0 || control || c == 0x7F) {
      char got[32];
      std::snprintf(got, sizeof(got), "byte 0x%02X", c);
      throw SpecError({origin.file, line + origin.line_offset, column + origin.column_offset}, "",
                      std::string("expected UTF-8 text, got ") + got);
    }
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += length;
  }
}

}  // namespace

ConfigNode ParseYaml(std::string_view text, const YamlOrigin& origin) {
  RequireText(text, origin);
  Converter converter(origin);
  const SourceLocation start{origin.file, 1 + origin.line_offset, 1 + origin.column_offset};
  YAML::Node document;
  std::optional<YAML::Mark> second_document;
  try {
    document = YAML::Load(std::string(text));
    second_document = SecondDocumentStart(text);
  } catch (const YAML::Exception& e) {
    throw SpecError(converter.Locate(e.mark), "", "expected valid YAML, got " + e.msg);
  }
  if (second_document) {
    throw SpecError(converter.Locate(*second_document), "",
                    "expected one YAML document, got 2 or more");
  }
  if (!document.IsDefined() || document.IsNull()) {
    ConfigNode empty;
    empty.location = start;
    return empty;
  }
  return converter.Convert(document, start, 0);
}

}  // namespace auvsim
