#include "engine/spec/write_archive.h"

#include <cstdio>

#include "engine/spec/load_world.h"

namespace auvsim {

std::string QuoteYamlString(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          char escaped[8];
          std::snprintf(escaped, sizeof(escaped), "\\x%02x", static_cast<unsigned char>(c));
          out += escaped;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string WriteWorldYaml(const WorldSpec& spec) {
  WorldSpec copy = spec;
  std::string header =
      "# auvsim resolved world: every key with its final value (includes merged, --set applied,\n"
      "# defaults filled in). Loading this file gives back exactly the same world.\n";
  if (!copy.include.empty()) {
    header += "# Merged from the includes:";
    for (const std::string& file : copy.include) {
      header += ' ';
      header += QuoteYamlString(file);
    }
    header += "\n";
    copy.include.clear();  // already merged; the paths would not resolve from the run folder
  }
  WriteArchive archive;
  archive.WriteRoot(&copy);
  return header + archive.text();
}

}  // namespace auvsim
