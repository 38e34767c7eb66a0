#include "engine/spec/config_tree.h"
#include "engine/spec/load_world.h"

namespace auvsim {
namespace {

std::string FormatSpecError(const SourceLocation& where, const std::string& key_path,
                            const std::string& message) {
  std::string out = FormatLocation(where);
  if (!out.empty()) out += ": ";
  if (!key_path.empty()) out += key_path + ": ";
  return out + message;
}

}  // namespace

SpecError::SpecError(const SourceLocation& where, const std::string& key_path,
                     const std::string& message)
    : std::runtime_error(FormatSpecError(where, key_path, message)),
      where_(where),
      key_path_(key_path) {}

}  // namespace auvsim
