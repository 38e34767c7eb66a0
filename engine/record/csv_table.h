#pragma once
// A CSV file with one header row, read into columns looked up by name. Numeric cells accept
// anything strtod does (including inf/nan); malformed input throws CsvError naming file:line.

#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace auvsim {

class CsvError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CsvTable {
 public:
  // `text_columns` are kept as strings; every other column must be numeric.
  static CsvTable Read(const std::filesystem::path& file,
                       const std::set<std::string>& text_columns = {});
  static CsvTable Parse(const std::string& text, const std::string& display_name,
                        const std::set<std::string>& text_columns = {});

  const std::string& name() const { return name_; }
  int rows() const { return rows_; }
  bool Has(const std::string& column) const;
  // Throws CsvError "file: missing column 'x' (columns: ...)".
  const std::vector<double>& Numbers(const std::string& column) const;
  const std::vector<std::string>& Texts(const std::string& column) const;
  // 1-based line of data row `row` in the file (for error messages of callers).
  int LineOf(int row) const { return row + 2; }

 private:
  int IndexOf(const std::string& column) const;

  std::string name_;
  std::vector<std::string> header_;
  std::vector<bool> is_text_;
  std::vector<std::vector<double>> numbers_;     // per column (empty for text columns)
  std::vector<std::vector<std::string>> texts_;  // per column (empty for numeric columns)
  int rows_ = 0;
};

}  // namespace auvsim
