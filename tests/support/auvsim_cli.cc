#include "tests/support/auvsim_cli.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <optional>
#include <stdexcept>

#include "engine/record/file_text.h"

namespace auvsim::testing {

namespace fs = std::filesystem;

std::string ReadAll(const fs::path& file) { return ReadFileText(file).value_or(""); }

std::string SourceFileText(const std::string& relative) {
  const fs::path file = fs::path(AUVSIM_SOURCE_DIR) / relative;
  std::optional<std::string> text = ReadFileText(file);
  if (!text) throw std::runtime_error("cannot read test data " + file.string());
  return *std::move(text);
}

pid_t SpawnAuvsim(const std::vector<std::string>& args, const fs::path& log, const fs::path& cwd) {
  // Everything the child needs is prepared before fork: after it only async-signal-safe calls.
  std::vector<std::string> strings = {(fs::path(AUVSIM_BINARY_DIR) / "auvsim").string()};
  strings.insert(strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : strings) argv.push_back(s.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(126);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0 || dup2(fd, 1) < 0 || dup2(fd, 2) < 0) _exit(126);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

int WaitForExit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int RunAuvsim(const std::vector<std::string>& args, const fs::path& log, const fs::path& cwd) {
  return WaitForExit(SpawnAuvsim(args, log, cwd));
}

}  // namespace auvsim::testing
