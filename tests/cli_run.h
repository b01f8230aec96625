// Runs the mcdpr program for the end-to-end tests.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

struct Result {
  int code;
  std::string out;
};

// Runs mcdpr with `args`, under the environment assignments `env` ("NAME=VALUE ...") if any, or
// under `wrapper` (a command that runs the rest of the line, such as prlimit) if any.
inline Result RunCli(const std::string& args, const std::string& env = "",
                     const std::string& wrapper = "") {
  const std::string cmd = (env.empty() ? "" : "env " + env + " ") +
                          (wrapper.empty() ? "" : wrapper + " ") + std::string(MCDPR_CLI) + " " +
                          args + " 2>&1";
  Result r{-1, ""};
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  while (fgets(buf.data(), buf.size(), pipe)) r.out += buf.data();
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// A fresh folder for one test, under the system's temporary folder.
inline std::filesystem::path ScratchDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("mcdpr-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}
