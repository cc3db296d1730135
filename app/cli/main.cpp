// SPDX-License-Identifier: AGPL-3.0-or-later
// splinewave — the command-line tool. Each subcommand lives in its own file (cmd_*.cpp) and
// registers itself through cli_commands.hpp.
#include "cli_commands.hpp"
#include "settings_options.hpp"

#include "splinewave/error.hpp"
#include "splinewave/util/allocator_tuning.hpp"

#include <CLI/CLI.hpp>
#include <iostream>

int main(int argc, char** argv) {
  splinewave::util::tuneAllocator(argv);
  CLI::App app{"splinewave — multiresolution B-spline wavelet compression and reconstruction"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "splinewave 0.1.0");
  for (const auto& registerCommand : splinewave::cli::commandRegistry()) registerCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const splinewave::InvalidSetting& e) {
    // The core names the setting; the command line says which flag that is.
    std::cerr << "splinewave: " << splinewave::cli::flagOf(e.setting()) << ": " << e.what() << "\n";
    return 1;
  } catch (const splinewave::Error& e) {
    std::cerr << "splinewave: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "splinewave: internal error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
