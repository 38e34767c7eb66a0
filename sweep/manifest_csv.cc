#include "sweep/manifest_csv.h"

#include <stdexcept>

#include "engine/record/file_text.h"

namespace auvsim {

void AppendCsvCell(std::string* out, const std::string& cell) {
  if (cell.find_first_of(",\"\n\r") == std::string::npos) {
    out->append(cell);
    return;
  }
  out->push_back('"');
  for (char c : cell) {
    if (c == '"') out->push_back('"');
    out->push_back(c);
  }
  out->push_back('"');
}

std::vector<std::vector<std::string>> ParseCsvRows(const std::string& text,
                                                   const std::string& display_name) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string cell;
  int line = 1;
  size_t i = 0;
  bool any = false;  // something on the current row
  while (i < text.size()) {
    const char c = text[i];
    if (c == '"' && cell.empty()) {
      const int start_line = line;
      ++i;
      for (;;) {
        if (i >= text.size()) {
          throw std::runtime_error(display_name + ":" + std::to_string(start_line) +
                                   ": unterminated quoted cell");
        }
        if (text[i] == '"') {
          if (i + 1 < text.size() && text[i + 1] == '"') {
            cell.push_back('"');
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        if (text[i] == '\n') ++line;
        cell.push_back(text[i++]);
      }
      if (i < text.size() && text[i] != ',' && text[i] != '\n' && text[i] != '\r') {
        throw std::runtime_error(display_name + ":" + std::to_string(line) +
                                 ": text after a quoted cell");
      }
      any = true;
      continue;
    }
    if (c == ',') {
      row.push_back(std::move(cell));
      cell.clear();
      any = true;
      ++i;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      if (any || !cell.empty()) {
        row.push_back(std::move(cell));
        rows.push_back(std::move(row));
      }
      cell.clear();
      row.clear();
      any = false;
      ++line;
      ++i;
    } else {
      cell.push_back(c);
      any = true;
      ++i;
    }
  }
  if (any || !cell.empty()) {
    row.push_back(std::move(cell));
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string ManifestToCsv(const Manifest& manifest) {
  std::string out = "run";
  for (const std::string& key : manifest.keys) {
    out.push_back(',');
    AppendCsvCell(&out, key);
  }
  out.push_back('\n');
  for (const Manifest::Run& run : manifest.runs) {
    out += run.id;
    for (const std::string& value : run.values) {
      out.push_back(',');
      AppendCsvCell(&out, value);
    }
    out.push_back('\n');
  }
  return out;
}

Manifest ManifestFromCsv(const std::string& text, const std::string& display_name) {
  const std::vector<std::vector<std::string>> rows = ParseCsvRows(text, display_name);
  if (rows.empty() || rows[0].empty() || rows[0][0] != "run") {
    throw std::runtime_error(display_name + ":1: expected a header starting with 'run'");
  }
  Manifest m;
  m.keys.assign(rows[0].begin() + 1, rows[0].end());
  for (size_t r = 1; r < rows.size(); ++r) {
    if (rows[r].size() != rows[0].size()) {
      throw std::runtime_error(display_name + ": row " + std::to_string(r) + ": expected " +
                               std::to_string(rows[0].size()) + " cells, got " +
                               std::to_string(rows[r].size()));
    }
    m.runs.push_back({rows[r][0], std::vector<std::string>(rows[r].begin() + 1, rows[r].end())});
  }
  return m;
}

Manifest ReadManifest(const std::filesystem::path& file) {
  const std::optional<std::string> text = ReadFileText(file);
  if (!text) throw std::runtime_error("cannot read " + file.string());
  return ManifestFromCsv(*text, file.string());
}

}  // namespace auvsim
