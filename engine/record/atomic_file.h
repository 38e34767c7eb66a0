#pragma once
// Output files that appear whole or not at all: written to a temporary name in the same
// folder, flushed, fsync'ed and renamed over the final name on Commit(). Destroying an
// uncommitted file removes the temporary, so an interrupted write never leaves a corrupt file.

#include <cstdio>
#include <filesystem>
#include <string_view>

namespace auvsim {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path final_path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void Write(std::string_view text);
  // Flushes buffered text so far to the temporary (not yet visible under the final name).
  void Flush();
  // Makes the file visible under its final name. Throws std::runtime_error on I/O failure
  // (disk full, folder removed), naming the file and the system error.
  void Commit();
  const std::filesystem::path& path() const { return final_path_; }

 private:
  std::filesystem::path final_path_;
  std::filesystem::path temp_path_;
  std::FILE* file_ = nullptr;
};

// Writes `text` to `path` atomically.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view text);

}  // namespace auvsim
