#include "engine/record/file_text.h"

#include <fstream>
#include <sstream>

namespace auvsim {

std::optional<std::string> ReadFileText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace auvsim
