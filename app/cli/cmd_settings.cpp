// SPDX-License-Identifier: AGPL-3.0-or-later
// `splinewave settings [--json]`: the settings schema — every setting's group, name, flag, type,
// default, range or choices, the paper's choice and help — as a table or JSON.
#include "cli_commands.hpp"
#include "json_report.hpp"

#include "splinewave/app/settings.hpp"

#include <iostream>
#include <memory>

namespace splinewave::cli {

namespace {

const char* typeName(app::SettingType t) {
  switch (t) {
  case app::SettingType::Bool: return "bool";
  case app::SettingType::Integer: return "integer";
  case app::SettingType::Real: return "real";
  case app::SettingType::Choice: return "choice";
  case app::SettingType::RealList: return "list of reals";
  }
  return "?";
}

Registrar registerSettings([](CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("settings", "List every setting of the schema (the .swproj keys and CLI flags)");
  cmd->add_flag("--json", *json, "Print one JSON array on stdout");
  cmd->callback([json] {
    nlohmann::json all = nlohmann::json::array();
    for (const auto& s : app::schema()) {
      nlohmann::json j = {{"group", s.group}, {"name", s.name},  {"flag", s.cliFlag()}, {"type", typeName(s.type)},
                          {"default", s.defaultValue}, {"paper", s.paper}, {"help", s.help}};
      if (!s.choices.empty()) j["choices"] = s.choices;
      if (std::isfinite(s.min)) j["min"] = s.min;
      if (std::isfinite(s.max)) j["max"] = s.max;
      all.push_back(j);
    }
    if (*json) {
      printJson(all);
      return;
    }
    for (const auto& j : all)
      std::cout << j["group"].get<std::string>() << "." << j["name"].get<std::string>() << "  " << j["flag"].get<std::string>()
                << "  default " << j["default"].dump() << "\n    " << j["help"].get<std::string>() << "\n";
  });
});

} // namespace

} // namespace splinewave::cli
