#include "engine/spec/overrides.h"

#include <cctype>
#include <charconv>

#include "engine/spec/scalar_parse.h"
#include "engine/spec/yaml_parse.h"

namespace auvsim {
namespace {

SourceLocation At(size_t index) { return {kCommandLine, 1, static_cast<int>(index) + 1}; }

// 'text', appended piecewise (`"'" + std::string` trips a GCC 12 -Wrestrict false positive).
std::string Quoted(const std::string& text) {
  std::string out = "'";
  out += text;
  out += '\'';
  return out;
}

struct Segment {
  bool is_index = false;
  std::string key;
  size_t index = 0;
  size_t column = 0;  // 0-based position in the override string
};

std::vector<Segment> ParsePath(const std::string& text, size_t end) {
  std::vector<Segment> segments;
  size_t i = 0;
  auto fail = [&](size_t at, const std::string& got) {
    throw SpecError(At(at), text.substr(0, end),
                    "expected an override key path like a.b[2].c, got " + got);
  };
  while (i < end) {
    if (text[i] == '[') {
      const size_t close = text.find(']', i);
      if (close == std::string::npos || close > end) fail(i, "an unclosed '['");
      Segment s{true, {}, 0, i};
      const char* first = text.data() + i + 1;
      const char* last = text.data() + close;
      auto [ptr, ec] = std::from_chars(first, last, s.index);
      if (ec != std::errc() || ptr != last || first == last) {
        fail(i + 1, Quoted(text.substr(i + 1, close - i - 1)) + " as a list index");
      }
      segments.push_back(s);
      i = close + 1;
      if (i < end && text[i] != '.' && text[i] != '[')
        fail(i, Quoted(text.substr(i, 1)) + " after ']'");
      if (i < end && text[i] == '.') ++i;
      continue;
    }
    size_t stop = i;
    while (stop < end && text[stop] != '.' && text[stop] != '[') ++stop;
    if (stop == i) fail(i, "an empty key");
    segments.push_back({false, text.substr(i, stop - i), 0, i});
    i = stop;
    if (i < end && text[i] == '.') {
      ++i;
      if (i == end) fail(i, "a trailing '.'");
    }
  }
  if (segments.empty()) fail(0, "an empty path");
  return segments;
}

std::string PathUpTo(const std::vector<Segment>& segments, size_t count) {
  std::string path;
  for (size_t k = 0; k < count; ++k) {
    const Segment& s = segments[k];
    if (s.is_index) {
      path += '[';
      path += std::to_string(s.index);
      path += ']';
    } else {
      path += (path.empty() ? "" : ".") + s.key;
    }
  }
  return path;
}

}  // namespace

void ApplyOverride(ConfigNode* root, const std::string& override_text) {
  const size_t equals = override_text.find('=');
  if (equals == std::string::npos) {
    throw SpecError(
        At(0), "",
        "expected an override of the form key.path=value, got '" + override_text + "' (no '=')");
  }
  const std::vector<Segment> segments = ParsePath(override_text, equals);
  ConfigNode value = ParseYaml(std::string_view(override_text).substr(equals + 1),
                               {kCommandLine, 0, static_cast<int>(equals) + 1});
  if (value.IsNull()) value.location = At(equals + 1);

  ConfigNode* node = root;
  for (size_t k = 0; k < segments.size(); ++k) {
    const Segment& s = segments[k];
    const std::string here = PathUpTo(segments, k + 1);
    if (s.is_index) {
      if (node->IsNull()) {  // a key the file does not have yet: start an empty list
        node->kind = ConfigNode::Kind::kList;
        node->location = At(s.column);
      }
      if (!node->IsList()) {
        throw SpecError(At(s.column), here,
                        "expected a list to index into, got " + DescribeNode(*node));
      }
      if (s.index > node->items.size()) {
        throw SpecError(At(s.column), here,
                        "expected a list index in [0, " + std::to_string(node->items.size()) +
                            "] (the length appends), got " + std::to_string(s.index));
      }
      if (s.index == node->items.size()) {
        ConfigNode fresh;
        fresh.location = At(s.column);
        node->items.push_back(std::move(fresh));
      }
      node = &node->items[s.index];
    } else {
      if (node->IsNull()) {
        node->kind = ConfigNode::Kind::kMap;
        node->location = At(s.column);
      }
      if (!node->IsMap()) {
        throw SpecError(At(s.column), here,
                        "expected '" + PathUpTo(segments, k) + "' to be a map of keys, got " +
                            DescribeNode(*node));
      }
      ConfigEntry* entry = node->Find(s.key);
      if (!entry) {
        ConfigNode fresh;
        fresh.location = At(s.column);
        node->entries.push_back({s.key, At(s.column), std::move(fresh)});
        entry = &node->entries.back();
      } else {
        entry->key_location = At(s.column);
      }
      node = &entry->value;
    }
  }
  MergeInto(node, std::move(value));
}

}  // namespace auvsim
