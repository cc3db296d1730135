// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Runs a helper command (a Python reader or generator) and returns what it printed; tests use it
// to read files with independent readers (VTK's, python3-vtk9) and to make test data (pydicom).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>

namespace splinewave::test {

/// stdout of \p command (run by the shell); a non-zero exit status fails the calling test with
/// the command and its output (\p hint says which package is missing, if that is the cause).
inline std::string commandOutput(const std::string& command, const std::string& hint = "") {
  FILE* pipe = popen(command.c_str(), "r");
  EXPECT_NE(pipe, nullptr) << command;
  if (pipe == nullptr) return "";
  std::string out;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  const int rc = pclose(pipe);
  EXPECT_EQ(rc, 0) << command << " printed: " << out << hint;
  return out;
}

/// commandOutput() parsed as one JSON value (discarded on a parse error).
inline nlohmann::json commandJson(const std::string& command, const std::string& hint = "") {
  return nlohmann::json::parse(commandOutput(command, hint), nullptr, false);
}

} // namespace splinewave::test
