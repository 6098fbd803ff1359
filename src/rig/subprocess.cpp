#include "rigforge/rig/subprocess.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <thread>

extern char** environ;

namespace rigforge {

std::string stderrNote(const std::string& stderrText, size_t keptBytes) {
  if (stderrText.empty()) return {};
  std::string kept =
      stderrText.size() <= keptBytes ? stderrText : "…" + stderrText.substr(stderrText.size() - keptBytes);
  while (!kept.empty() && (kept.back() == '\n' || kept.back() == '\r')) kept.pop_back();
  return "; its stderr: " + kept;
}
namespace {

// Owns posix_spawn's attribute and file-action objects for one spawn.
class SpawnSetup {
 public:
  SpawnSetup() {
    posix_spawn_file_actions_init(&actions);
    posix_spawnattr_init(&attributes);
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
  }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;

  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attributes;
};

std::string absoluteOrNull(const std::string& path) {
  return path.empty() ? std::string("/dev/null") : std::filesystem::absolute(path).string();
}

std::string commandName(const SubprocessSpec& spec) { return spec.arguments.front(); }

}  // namespace

Result<SubprocessOutcome> runSubprocess(const SubprocessSpec& spec) {
  if (spec.arguments.empty() || spec.arguments.front().empty()) {
    return makeError(ErrorCode::kUsage, "expected a program to run, found an empty command", {}, "command");
  }
  if (!(spec.timeoutSeconds > 0.0)) {
    return makeError(ErrorCode::kUsage, "expected a time limit > 0 seconds", {}, "timeoutSeconds");
  }
  std::error_code ec;
  if (!spec.workingDirectory.empty() && !std::filesystem::is_directory(spec.workingDirectory, ec)) {
    return makeError(ErrorCode::kIo, "expected an existing working folder for " + commandName(spec),
                     spec.workingDirectory);
  }

  SpawnSetup setup;
  const std::string out = absoluteOrNull(spec.stdoutPath);
  const std::string err = absoluteOrNull(spec.stderrPath);
  posix_spawn_file_actions_addopen(&setup.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&setup.actions, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_addopen(&setup.actions, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  if (!spec.workingDirectory.empty()) {
    posix_spawn_file_actions_addchdir_np(&setup.actions, spec.workingDirectory.c_str());
  }
  sigset_t noSignals;
  sigemptyset(&noSignals);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigmask(&setup.attributes, &noSignals);
  posix_spawnattr_setsigdefault(&setup.attributes, &defaults);
  posix_spawnattr_setpgroup(&setup.attributes, 0);
  posix_spawnattr_setflags(&setup.attributes,
                           POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);

  std::vector<char*> argv;
  argv.reserve(spec.arguments.size() + 1);
  for (const std::string& argument : spec.arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);

  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, argv[0], &setup.actions, &setup.attributes, argv.data(), environ);
  if (spawned != 0) {
    return makeError(ErrorCode::kIo,
                     "could not start \"" + commandName(spec) + "\": " + std::strerror(spawned),
                     commandName(spec));
  }

  SubprocessOutcome outcome;
  int status = 0;
  const auto deadline = start + std::chrono::duration<double>(spec.timeoutSeconds);
  while (true) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) {
      return makeError(ErrorCode::kIo, std::string("could not wait for the program: ") + std::strerror(errno),
                       commandName(spec));
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      kill(-pid, SIGKILL);
      while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      outcome.timedOut = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(-pid, SIGKILL);  // children the program left running belong to its group
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (WIFEXITED(status)) {
    outcome.exitCode = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    outcome.exitCode = 128 + WTERMSIG(status);
  }
  return outcome;
}

}  // namespace rigforge
