// Any text must either load into a validated WorldSpec or fail with a SpecError; anything else
// (crash, hang, leak, sanitizer report, other exception) is a bug. A spec that loads must also
// survive a write/read round trip unchanged.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "engine/spec/load_world.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auvsim::LoadedWorld loaded =
        auvsim::LoadWorldString(text, "fuzz.yaml", {}, "/nonexistent");
    const std::string written = auvsim::WriteWorldYaml(loaded.spec);
    const auvsim::LoadedWorld again =
        auvsim::LoadWorldString(written, "fuzz.yaml", {}, "/nonexistent");
    if (auvsim::WriteWorldYaml(again.spec) != written) std::abort();
  } catch (const auvsim::SpecError&) {
    // Rejected with a located message: the expected outcome for bad input.
  }
  return 0;
}
