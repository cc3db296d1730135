// SPDX-License-Identifier: AGPL-3.0-or-later
#include "cli_commands.hpp"

namespace splinewave::cli {
std::vector<CommandRegistration>& commandRegistry() {
  static std::vector<CommandRegistration> registry;
  return registry;
}
} // namespace splinewave::cli
