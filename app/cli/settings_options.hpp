// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Command-line options made from the settings schema (splinewave/app/settings.hpp): one option
// per setting, `--name-with-dashes VALUE` (Bool settings: `--name` / `--no-name`), its help text
// and default from the schema, the value parsed and checked by the schema.
#include "splinewave/app/settings.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <initializer_list>
#include <string_view>

namespace splinewave::cli {

/// The settings of one group a command takes, as given on its command line.
struct SettingOptions {
  std::string group;
  nlohmann::json given = nlohmann::json::object(); ///< only the settings that were given
  /// The group's validated JSON form: defaults + given (+ \p overrides first).
  nlohmann::json values(const nlohmann::json& overrides = nlohmann::json::object()) const;
};

/// Adds the options of settings \p names of \p group to \p cmd, collecting into \p out (which
/// must outlive the parse).
void addSettingOptions(CLI::App* cmd, std::string_view group, std::initializer_list<std::string_view> names,
                       SettingOptions& out);

/// The meshing options of `mesh`, `iso` and `region`.
void addMeshOptions(CLI::App* cmd, SettingOptions& out);

/// "--bits" for the schema's setting name "bits" (any group), else "--" + name with dashes.
std::string flagOf(const std::string& settingName);

} // namespace splinewave::cli
