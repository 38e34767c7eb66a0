// worlds/README.md against the loader: its complete example loads, and its schema tables list
// exactly the keys the spec structs' Serialize visitors know.
//
// Key paths (both sides use the same spelling, the one of --set and error messages without
// indices): keys joined by '.', "[]" for every entry of a list, and a variant's kind as a key of
// its own (`- ellipsoid: {...}` gives obstacles[].ellipsoid.radii). Every key counts, maps
// included (vehicle, vehicle.actuation.thrust), so a new field or a new nested struct must be
// documented. README convention: in the Schema section, a table whose first header cell ends
// with the word "key" documents keys; the code spans before that word are the path prefixes its
// rows continue (none = top level), and each code span in a row's first cell is one key.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "engine/spec/archive_traits.h"
#include "engine/spec/load_world.h"
#include "engine/spec/world_spec.h"

namespace auvsim {
namespace {

namespace fs = std::filesystem;

const fs::path kWorldsDir = fs::path(AUVSIM_SOURCE_DIR) / "worlds";

std::string ReadReadme() {
  std::ifstream in(kWorldsDir / "README.md");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The lines of the section that starts with the `heading` line, up to the next heading of the
// same level.
std::vector<std::string> Section(const std::vector<std::string>& lines,
                                 const std::string& heading) {
  const std::string level = heading.substr(0, heading.find(' ') + 1);
  std::vector<std::string> section;
  bool inside = false;
  for (const std::string& line : lines) {
    if (line == heading) {
      inside = true;
      continue;
    }
    if (inside && line.rfind(level, 0) == 0) break;
    if (inside) section.push_back(line);
  }
  return section;
}

// ---------------------------------------------------------------- the loader's keys

struct KeyPathArchive;

template <class T>
concept Serializable = requires(T t, KeyPathArchive* a) {
  t.Serialize(a);
};

// Records the dotted path of every key a Serialize visitor names, recursing into nested structs,
// list elements ("[]") and variant kinds.
struct KeyPathArchive {
  std::string prefix;
  std::set<std::string>* paths;

  template <class T, class... C>
  void Visit(const char* name, T*, const C&...) {
    const std::string path = prefix + name;
    paths->insert(path);
    AddKeysBelow<typename archive::StripOptional<T>::type>(path);
  }

  template <class T>
  void AddKeysBelow(const std::string& path) {
    if constexpr (archive::IsStdVector<T>::value) {
      AddKeysBelow<typename T::value_type>(path + "[]");
    } else if constexpr (archive::IsVariant<T>::value) {
      AddKindKeys(path, static_cast<T*>(nullptr));
    } else if constexpr (Serializable<T>) {
      T value;
      KeyPathArchive below{path + ".", paths};
      value.Serialize(&below);
    }
  }

  template <class... Kinds>
  void AddKindKeys(const std::string& path, std::variant<Kinds...>*) {
    (
        [&] {
          const std::string kind_path = path + "." + Kinds::kKey;
          paths->insert(kind_path);
          AddKeysBelow<Kinds>(kind_path);
        }(),
        ...);
  }
};

std::set<std::string> LoaderKeys() {
  std::set<std::string> paths;
  WorldSpec spec;
  KeyPathArchive archive{"", &paths};
  spec.Serialize(&archive);
  return paths;
}

// ---------------------------------------------------------------- the README's keys

std::string Trim(std::string_view s) {
  const size_t begin = s.find_first_not_of(" \t");
  if (begin == std::string_view::npos) return {};
  const size_t end = s.find_last_not_of(" \t");
  return std::string(s.substr(begin, end - begin + 1));
}

// Cells of a Markdown table row; "\|" inside a cell is not a separator.
std::vector<std::string> Cells(const std::string& row) {
  std::vector<std::string> cells;
  std::string cell;
  for (size_t i = 0; i < row.size(); ++i) {
    if (row[i] == '\\' && i + 1 < row.size() && row[i + 1] == '|') {
      cell += "\\|";
      ++i;
    } else if (row[i] == '|') {
      cells.push_back(Trim(cell));
      cell.clear();
    } else {
      cell += row[i];
    }
  }
  // A row starts and ends with '|': drop the empty text before the first one.
  if (!cells.empty()) cells.erase(cells.begin());
  return cells;
}

std::vector<std::string> CodeSpans(const std::string& text) {
  std::vector<std::string> spans;
  for (size_t open = text.find('`'); open != std::string::npos; open = text.find('`', open)) {
    const size_t close = text.find('`', open + 1);
    if (close == std::string::npos) break;
    spans.push_back(text.substr(open + 1, close - open - 1));
    open = close + 1;
  }
  return spans;
}

struct DocumentedKeys {
  std::set<std::string> paths;
  std::vector<std::string> problems;  // malformed key tables
};

DocumentedKeys ReadmeKeys(const std::vector<std::string>& schema) {
  DocumentedKeys keys;
  for (size_t i = 0; i < schema.size(); ++i) {
    if (schema[i].rfind('|', 0) != 0) continue;
    const std::string header = Cells(schema[i]).front();
    const bool key_table = header == "key" || header.ends_with(" key");
    std::vector<std::string> prefixes = CodeSpans(header);
    if (prefixes.empty()) prefixes.push_back("");
    for (const std::string& prefix : prefixes) {
      if (key_table && !prefix.empty() && !prefix.ends_with('.')) {
        keys.problems.push_back("prefix `" + prefix + "` does not end with '.': " + schema[i]);
      }
    }
    size_t row = i + 2;  // past the header and the |---| line
    for (; row < schema.size() && schema[row].rfind('|', 0) == 0; ++row) {
      if (!key_table) continue;
      const std::vector<std::string> names = CodeSpans(Cells(schema[row]).front());
      if (names.empty()) keys.problems.push_back("row without a key: " + schema[row]);
      for (const std::string& prefix : prefixes) {
        for (const std::string& name : names) keys.paths.insert(prefix + name);
      }
    }
    i = row;
  }
  return keys;
}

std::string Listed(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += "\n  " + item;
  return out;
}

TEST(WorldsReadme, SchemaTablesListExactlyTheKeysTheLoaderKnows) {
  const std::vector<std::string> schema = Section(Lines(ReadReadme()), "## Schema");
  ASSERT_FALSE(schema.empty()) << "worlds/README.md has no '## Schema' section";
  const DocumentedKeys documented = ReadmeKeys(schema);
  EXPECT_TRUE(documented.problems.empty()) << Listed(documented.problems);

  const std::set<std::string> known = LoaderKeys();
  std::vector<std::string> unknown, undocumented;
  for (const std::string& path : documented.paths) {
    if (!known.contains(path)) unknown.push_back(path);
  }
  for (const std::string& path : known) {
    if (!documented.paths.contains(path)) undocumented.push_back(path);
  }
  EXPECT_TRUE(unknown.empty()) << "worlds/README.md documents keys the loader does not know:"
                               << Listed(unknown);
  EXPECT_TRUE(undocumented.empty())
      << "keys the loader knows that the worlds/README.md schema tables do not list:"
      << Listed(undocumented);
}

// The parser and the key archive follow the convention this file states.
TEST(WorldsReadme, KeyPathsSpellListEntriesAndKindsAsDocumented) {
  const std::set<std::string> known = LoaderKeys();
  EXPECT_TRUE(known.contains("controller.mpc.horizon"));
  EXPECT_TRUE(known.contains("controller.schedule[].inputs"));
  EXPECT_TRUE(known.contains("obstacles[].mesh.motion.velocity"));
  EXPECT_TRUE(known.contains("mission.goal.tolerance"));  // through the optional
  EXPECT_FALSE(known.contains("obstacles[]"));
  EXPECT_FALSE(known.contains("mission.reference.points[]"));  // a list of vectors is one value

  const DocumentedKeys keys = ReadmeKeys({
      "| `a.`, `b.` key | meaning |",
      "|---|---|",
      "| `x`, `y` | type `p` \\| `q` |",
      "",
      "| model | states |",
      "|---|---|",
      "| `m` | 3 |",
      "",
      "| key | meaning |",
      "|---|---|",
      "| `top` | |",
  });
  EXPECT_TRUE(keys.problems.empty()) << Listed(keys.problems);
  EXPECT_EQ(keys.paths, (std::set<std::string>{"a.x", "a.y", "b.x", "b.y", "top"}));
}

// ---------------------------------------------------------------- the complete example

// The first ```yaml block of the "A complete example" section.
std::string CompleteExample() {
  const std::vector<std::string> section = Section(Lines(ReadReadme()), "## A complete example");
  std::string yaml;
  bool inside = false;
  for (const std::string& line : section) {
    if (!inside && line == "```yaml") {
      inside = true;
    } else if (inside && line == "```") {
      return yaml;
    } else if (inside) {
      yaml += line + "\n";
    }
  }
  return {};
}

TEST(WorldsReadme, CompleteExampleLoadsAndValidates) {
  const std::string yaml = CompleteExample();
  ASSERT_FALSE(yaml.empty()) << "no ```yaml block under '## A complete example'";

  // Loaded as if it were a file in worlds/: its includes and mesh paths are written that way.
  LoadedWorld world;
  try {
    world = LoadWorldString(yaml, "readme_example.yaml", {}, kWorldsDir);
  } catch (const SpecError& e) {
    FAIL() << "the worlds/README.md example does not load: " << e.what();
  }
  EXPECT_EQ(world.spec.name, "dodge_two_rocks");

  // The loader leaves mesh files to world compilation (engine/world); check the example names
  // files that exist beside the world file, as its comment says.
  int meshes = 0;
  for (const ObstacleSpec& obstacle : world.spec.obstacles) {
    if (const auto* mesh = std::get_if<MeshSpec>(&obstacle)) {
      ++meshes;
      const fs::path beside = world.file.parent_path() / mesh->file;
      EXPECT_TRUE(fs::is_regular_file(beside))
          << "the example's mesh '" << mesh->file << "' is not a file beside worlds/: " << beside;
    }
  }
  EXPECT_GT(meshes, 0) << "the complete example shows no mesh obstacle";
}

}  // namespace
}  // namespace auvsim
