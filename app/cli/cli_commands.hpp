// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Subcommand registry: each cmd_*.cpp adds a function that attaches its CLI11 subcommand (with
// a callback doing the work) to the app. Callbacks throw splinewave::Error on failure; main()
// prints the message and exits 1.
#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace splinewave::cli {

using CommandRegistration = std::function<void(CLI::App&)>;

/// All registered subcommands.
std::vector<CommandRegistration>& commandRegistry();

/// Static registration helper: `static Registrar r([](CLI::App& app){ ... });`
struct Registrar {
  explicit Registrar(CommandRegistration f) { commandRegistry().push_back(std::move(f)); }
};

} // namespace splinewave::cli
