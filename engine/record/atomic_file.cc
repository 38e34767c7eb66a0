#include "engine/record/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace auvsim {
namespace {

[[noreturn]] void ThrowIoError(const std::string& what, const std::filesystem::path& path) {
  throw std::runtime_error(what + " " + path.string() + ": " + std::strerror(errno));
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path final_path) : final_path_(std::move(final_path)) {
  temp_path_ = final_path_;
  temp_path_ += ".partial";
  file_ = std::fopen(temp_path_.c_str(), "wb");
  if (file_ == nullptr) ThrowIoError("cannot create", temp_path_);
}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) {
    std::fclose(file_);
    std::filesystem::remove(temp_path_);
  }
}

void AtomicFile::Write(std::string_view text) {
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) {
    ThrowIoError("cannot write", temp_path_);
  }
}

void AtomicFile::Flush() {
  if (std::fflush(file_) != 0) ThrowIoError("cannot write", temp_path_);
}

void AtomicFile::Commit() {
  Flush();
  if (fsync(fileno(file_)) != 0) ThrowIoError("cannot sync", temp_path_);
  if (std::fclose(file_) != 0) {
    file_ = nullptr;
    ThrowIoError("cannot close", temp_path_);
  }
  file_ = nullptr;
  if (std::rename(temp_path_.c_str(), final_path_.c_str()) != 0) {
    ThrowIoError("cannot rename into", final_path_);
  }
}

void WriteFileAtomically(const std::filesystem::path& path, std::string_view text) {
  AtomicFile file(path);
  file.Write(text);
  file.Commit();
}

}  // namespace auvsim
