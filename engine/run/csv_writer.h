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
std::string CsvHeader(const std::vector<std::string>& columns);

}  // namespace auvsim
