#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "rigforge/render/image.hpp"

namespace rigforge::testing {

// What one scripted run of rigforge-studio did: its exit code, what it printed on stderr, the session state
// it wrote (--state) and the screenshot (--screenshot), both empty when it wrote none.
struct StudioRun {
  int exitCode = -1;
  std::string err;
  nlohmann::json state;
  RgbaImage screenshot;
};

// An X server of its own for one test: Xvfb on the first free display (it picks one and reports it through
// -displayfd, so tests running at the same time never collide), stopped when the object goes.
class VirtualDisplay {
 public:
  VirtualDisplay() {
    int pipeEnds[2];
    if (pipe(pipeEnds) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      close(pipeEnds[0]);
      const int devNull = open("/dev/null", O_WRONLY);
      dup2(devNull, STDERR_FILENO);
      const std::string fd = std::to_string(pipeEnds[1]);
      execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1600x900x24", "-nolisten", "tcp",
             "-noreset", static_cast<char*>(nullptr));
      _exit(127);
    }
    close(pipeEnds[1]);
    pollfd ready{pipeEnds[0], POLLIN, 0};
    std::string number;
    char c = 0;
    while (poll(&ready, 1, 30000) > 0 && read(pipeEnds[0], &c, 1) == 1 && c != '\n') number += c;
    close(pipeEnds[0]);
    if (!number.empty()) display_ = ":" + number;
  }
  ~VirtualDisplay() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
  }
  VirtualDisplay(const VirtualDisplay&) = delete;
  VirtualDisplay& operator=(const VirtualDisplay&) = delete;

  // ":N", or "" when Xvfb did not start.
  const std::string& name() const { return display_; }

 private:
  pid_t pid_ = -1;
  std::string display_;
};

// Whether the session's log (in a --state dump) has a message of `level` ("info", "warning", "error", or ""
// for any) containing `text`.
inline bool studioLogHas(const nlohmann::json& state, const std::string& level, const std::string& text) {
  for (const nlohmann::json& message : state["log"]) {
    if ((level.empty() || message["level"] == level) &&
        message["text"].get<std::string>().find(text) != std::string::npos) {
      return true;
    }
  }
  return false;
}

// Writes a studio script (the "actions" array given as JSON text) into `folder` and returns its path.
inline std::string writeStudioScript(const std::string& folder, const std::string& name,
                                     const std::string& actions) {
  const std::string path = folder + "/" + name;
  std::ofstream(path) << R"({"rigforge": "studio-script", "version": 1, "actions": )" << actions << "}\n";
  return path;
}

// Runs rigforge-studio on a fresh virtual display with a 1600×900 window, no kept preferences unless the
// arguments name a file, the given extra arguments, and --state/--screenshot into `folder`.
inline StudioRun runStudio(const std::string& folder, std::vector<std::string> arguments,
                           bool screenshot = true) {
  StudioRun run;
  VirtualDisplay display;
  if (display.name().empty()) {
    run.err = "Xvfb did not start";
    return run;
  }
  const std::string statePath = folder + "/state.json";
  const std::string shotPath = folder + "/screenshot.png";
  const std::string errPath = folder + "/stderr.txt";
  std::remove(statePath.c_str());
  std::remove(shotPath.c_str());
  std::vector<std::string> all = {RIGFORGE_STUDIO_EXE, "--size", "1600x900", "--state", statePath};
  if (screenshot) all.insert(all.end(), {"--screenshot", shotPath});
  bool hasPreferences = false;
  for (const std::string& argument : arguments)
    hasPreferences = hasPreferences || argument == "--preferences";
  if (!hasPreferences) all.insert(all.end(), {"--preferences", "none"});
  all.insert(all.end(), arguments.begin(), arguments.end());
  const pid_t child = fork();
  if (child == 0) {
    const int err = open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(err, STDERR_FILENO);
    setenv("DISPLAY", display.name().c_str(), 1);
    std::vector<char*> argv;
    for (std::string& argument : all) argv.push_back(argument.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(child, &status, 0);
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::stringstream err;
  err << std::ifstream(errPath).rdbuf();
  run.err = err.str();
  std::ifstream state(statePath);
  if (state) run.state = nlohmann::json::parse(state, nullptr, false);
  if (Result<RgbaImage> image = loadPng(shotPath); image) run.screenshot = std::move(*image);
  return run;
}

}  // namespace rigforge::testing
