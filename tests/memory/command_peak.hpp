// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// The peak resident size of a `splinewave` command run as a child process, as
// scripts/bench_scale.py measures it (with the allocator settings the command ships with).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace splinewave::testing {

/// Peak resident bytes (ru_maxrss) of the `splinewave` command with \p args, run as a child
/// process the way the benchmark runs it; nullopt if it could not be run or failed.
inline std::optional<std::size_t> commandPeak(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  std::string exe = SPLINEWAVE_CLI;
  argv.push_back(exe.data());
  std::vector<std::string> copy = args;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return std::nullopt;
  if (pid == 0) {
    if (!freopen("/dev/null", "w", stdout)) _exit(126);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
  return std::size_t(usage.ru_maxrss) * 1024;
}

/// The command's own footprint (libraries loaded): the peak of `splinewave settings`.
inline std::optional<std::size_t> commandBase() { return commandPeak({"settings"}); }

} // namespace splinewave::testing
