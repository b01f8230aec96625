// SPDX-License-Identifier: BSD-3-Clause
// Runs the mcdpr program for the end-to-end tests.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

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

// Runs mcdpr with `args`, sends `signal` after `delay_s`, and returns the seconds it took to
// exit after the signal; `exit_code` is its code (-1 if it did not exit normally).
inline double SecondsToStop(const std::vector<std::string>& args, double delay_s, int signal,
                            int* exit_code) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::freopen("/dev/null", "w", stderr);
    std::freopen("/dev/null", "w", stdout);
    std::vector<char*> argv = {const_cast<char*>(MCDPR_CLI)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(MCDPR_CLI, argv.data());
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(delay_s));
  const auto sent = std::chrono::steady_clock::now();
  kill(pid, signal);
  int status = 0;
  waitpid(pid, &status, 0);
  *exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
}
