#include "engine/record/csv_writer.h"

#include <charconv>
#include <cmath>

namespace auvsim {

void AppendNumber(std::string* out, double value) {
  if (std::isnan(value)) {
    out->append("nan");
    return;
  }
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out->append(buffer, result.ptr);
}

void AppendCsvRow(std::string* out, const double* values, size_t count) {
  for (size_t i = 0; i < count; ++i) {
    if (i > 0) out->push_back(',');
    AppendNumber(out, values[i]);
  }
  out->push_back('\n');
}

}  // namespace auvsim
