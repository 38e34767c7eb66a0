#include "sweep/sweep_dir.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <nlohmann/json.hpp>

#include "engine/record/atomic_file.h"
#include "engine/record/file_text.h"
#include "engine/record/run_schema.h"
#include "sweep/manifest_csv.h"

namespace auvsim {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr const char* kSweepJson = "sweep.json";
constexpr const char* kManifestCsv = "manifest.csv";

}  // namespace

bool MetricsMarkDone(const Json& j, std::string* failure_reason) {
  if (!j.is_object() || !j.contains("stop_reason")) return false;
  if (j["stop_reason"] == "interrupted") return false;  // stopped by Ctrl-C: to be redone
  failure_reason->clear();
  if (j.contains("fault") && j["fault"].is_object()) {
    *failure_reason = "fault: " + j["fault"].value("what", std::string());
  } else if (j.value("collisions", 0) > 0) {
    *failure_reason = "collision";
  } else if (j.contains("goal_reached") && j["goal_reached"].is_boolean() &&
             !j["goal_reached"].get<bool>()) {
    *failure_reason = "goal not reached";
  } else if (j.contains("expectations") && j["expectations"].is_object()) {
    for (const auto& [name, e] : j["expectations"].items()) {
      if (e.is_object() && !e.value("ok", false)) {
        *failure_reason = "expectation: " + name;
        break;
      }
    }
  }
  return true;
}

const char* RunStateName(RunState state) {
  switch (state) {
    case RunState::kPending:
      return "pending";
    case RunState::kRunning:
      return "running";
    case RunState::kSucceeded:
      return "succeeded";
    case RunState::kFailed:
      return "failed";
  }
  return "?";
}

SweepDir CreateSweepDir(const fs::path& root, const SweepSpec& spec, const Manifest& manifest) {
  SweepDir dir;
  dir.root = root;
  dir.world = fs::absolute(spec.world).lexically_normal();
  dir.sweep_file = fs::absolute(spec.file).lexically_normal();
  dir.render = spec.render;
  dir.manifest = manifest;
  const std::string csv = ManifestToCsv(manifest);
  if (const auto existing = ReadFileText(root / kManifestCsv)) {
    if (*existing != csv) {
      throw SweepDirError(root.string() +
                          " holds a different sweep (its manifest.csv differs); "
                          "choose a new --out, or `auvsim sweep resume " +
                          root.string() + "`");
    }
    return OpenSweepDir(root);
  }
  std::error_code error;
  for (const char* sub : {"runs", "logs"}) fs::create_directories(root / sub, error);
  if (error) throw SweepDirError("cannot create " + root.string() + ": " + error.message());
  Json j;
  j["format"] = 1;
  j["sweep_file"] = dir.sweep_file.string();
  j["world"] = dir.world.string();
  j["render"] = dir.render;
  j["runs"] = manifest.runs.size();
  try {
    // The manifest last: its presence says the folder is complete.
    WriteFileAtomically(root / kSweepJson, j.dump(2) + "\n");
    WriteFileAtomically(root / kManifestCsv, csv);
  } catch (const std::exception& e) {
    throw SweepDirError(e.what());
  }
  return dir;
}

SweepDir OpenSweepDir(const fs::path& root) {
  const auto text = ReadFileText(root / kSweepJson);
  if (!text || !fs::exists(root / kManifestCsv)) {
    throw SweepDirError(root.string() + " is not a sweep folder (no sweep.json and manifest.csv)");
  }
  SweepDir dir;
  dir.root = root;
  try {
    const Json j = Json::parse(*text);
    dir.world = j.at("world").get<std::string>();
    dir.sweep_file = j.at("sweep_file").get<std::string>();
    dir.render = j.at("render").get<bool>();
    dir.manifest = ReadManifest(root / kManifestCsv);
    if (dir.manifest.runs.size() != j.at("runs").get<size_t>()) {
      throw std::runtime_error("manifest.csv has " + std::to_string(dir.manifest.runs.size()) +
                               " runs, sweep.json says " + j.at("runs").dump());
    }
  } catch (const std::exception& e) {
    throw SweepDirError((root / kSweepJson).string() + ": " + e.what());
  }
  return dir;
}

RunStatus ReadRunStatus(const SweepDir& dir, const std::string& id, Json* metrics) {
  RunStatus status;
  if (const auto text = ReadFileText(dir.RunDir(id) / run_schema::kMetricsFile)) {
    Json j = Json::parse(*text, nullptr, /*allow_exceptions=*/false);
    if (MetricsMarkDone(j, &status.reason)) {
      status.state = status.reason.empty() ? RunState::kSucceeded : RunState::kFailed;
      if (metrics) *metrics = std::move(j);
      return status;
    }
  }
  status.reason.clear();
  if (fs::exists(dir.LockFile(id)) && !RunLock::TryAcquire(dir.LockFile(id))) {
    status.state = RunState::kRunning;
    return status;
  }
  if (const auto exit_text = ReadFileText(dir.ExitFile(id))) {
    std::string code = *exit_text;
    while (!code.empty() && (code.back() == '\n' || code.back() == ' ')) code.pop_back();
    status.reason =
        "last attempt: " + code + " without a complete metrics.json (see logs/" + id + ".log)";
  }
  return status;
}

std::optional<RunLock> RunLock::TryAcquire(const fs::path& file) {
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw std::runtime_error("cannot open lock " + file.string() + ": " + std::strerror(errno));
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    return std::nullopt;
  }
  return RunLock(fd);
}

RunLock& RunLock::operator=(RunLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

RunLock::~RunLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace auvsim
