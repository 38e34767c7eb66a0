#include "engine/record/csv_table.h"

#include <cerrno>
#include <cstdlib>
#include <sstream>

#include "engine/record/file_text.h"

namespace auvsim {
namespace {

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

std::string Trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

}  // namespace

CsvTable CsvTable::Read(const std::filesystem::path& file,
                        const std::set<std::string>& text_columns) {
  const std::optional<std::string> text = ReadFileText(file);
  if (!text) throw CsvError(file.string() + ": cannot open for reading");
  return Parse(*text, file.string(), text_columns);
}

CsvTable CsvTable::Parse(const std::string& text, const std::string& display_name,
                         const std::set<std::string>& text_columns) {
  CsvTable table;
  table.name_ = display_name;
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_number;
    line = Trim(line);
    if (line.empty()) continue;
    std::vector<std::string> fields = SplitFields(line);
    for (std::string& f : fields) f = Trim(f);
    const std::string where = display_name + ":" + std::to_string(line_number) + ": ";
    if (!have_header) {
      if (line_number != 1) throw CsvError(where + "the header must be the first line");
      table.header_ = fields;
      for (const std::string& column : fields) {
        if (column.empty()) throw CsvError(where + "empty column name in the header");
        table.is_text_.push_back(text_columns.count(column) > 0);
      }
      table.numbers_.resize(fields.size());
      table.texts_.resize(fields.size());
      have_header = true;
      continue;
    }
    if (line_number != table.LineOf(table.rows_)) {
      throw CsvError(where + "blank line inside the data");
    }
    if (fields.size() != table.header_.size()) {
      throw CsvError(where + "expected " + std::to_string(table.header_.size()) + " fields, got " +
                     std::to_string(fields.size()));
    }
    for (size_t c = 0; c < fields.size(); ++c) {
      if (table.is_text_[c]) {
        table.texts_[c].push_back(fields[c]);
        continue;
      }
      const char* begin = fields[c].c_str();
      char* end = nullptr;
      errno = 0;
      const double value = std::strtod(begin, &end);
      if (fields[c].empty() || end != begin + fields[c].size()) {
        throw CsvError(where + "column '" + table.header_[c] + "': expected a number, got '" +
                       fields[c] + "'");
      }
      table.numbers_[c].push_back(value);
    }
    ++table.rows_;
  }
  if (!have_header) throw CsvError(display_name + ":1: empty file (no header row)");
  return table;
}

int CsvTable::IndexOf(const std::string& column) const {
  for (size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == column) return static_cast<int>(i);
  }
  return -1;
}

bool CsvTable::Has(const std::string& column) const { return IndexOf(column) >= 0; }

const std::vector<double>& CsvTable::Numbers(const std::string& column) const {
  const int i = IndexOf(column);
  if (i < 0) {
    std::string columns;
    for (const std::string& h : header_) columns += (columns.empty() ? "" : ",") + h;
    throw CsvError(name_ + ":1: missing column '" + column + "' (columns: " + columns + ")");
  }
  if (is_text_[i]) throw CsvError(name_ + ": column '" + column + "' is text, not numeric");
  return numbers_[i];
}

const std::vector<std::string>& CsvTable::Texts(const std::string& column) const {
  const int i = IndexOf(column);
  if (i < 0) throw CsvError(name_ + ":1: missing column '" + column + "'");
  if (!is_text_[i]) throw CsvError(name_ + ": column '" + column + "' is numeric, not text");
  return texts_[i];
}

}  // namespace auvsim
