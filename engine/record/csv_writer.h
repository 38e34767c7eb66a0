#pragma once
// CSV rows with doubles in their shortest round-trip form, so equal runs give byte-equal files
// and readers get back exactly the simulated values.

#include <string>
#include <string_view>
#include <vector>

namespace auvsim {

// Appends `value` in shortest round-trip decimal form ("inf", "-inf", "nan" for non-finite).
void AppendNumber(std::string* out, double value);
// Appends the values separated by commas and a newline.
void AppendCsvRow(std::string* out, const double* values, size_t count);
// The header row of `columns` (any range of strings or string views).
template <class Columns>
std::string CsvHeader(const Columns& columns) {
  std::string header;
  for (std::string_view c : columns) {
    if (!header.empty()) header.push_back(',');
    header.append(c);
  }
  header.push_back('\n');
  return header;
}

}  // namespace auvsim
