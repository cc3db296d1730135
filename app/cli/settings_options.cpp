// SPDX-License-Identifier: AGPL-3.0-or-later
#include "settings_options.hpp"

#include <sstream>

namespace splinewave::cli {

namespace {

std::string helpOf(const app::SettingSpec& s) {
  std::ostringstream h;
  h << s.help;
  if (!s.defaultValue.is_null() && s.type != app::SettingType::Bool &&
      !(s.type == app::SettingType::RealList && s.defaultValue.empty()))
    h << " (default " << (s.defaultValue.is_string() ? s.defaultValue.get<std::string>() : s.defaultValue.dump()) << ")";
  if (s.type == app::SettingType::Bool) h << (s.defaultValue.get<bool>() ? " (default on)" : " (default off)");
  return h.str();
}

} // namespace

nlohmann::json SettingOptions::values(const nlohmann::json& overrides) const {
  nlohmann::json merged = overrides;
  for (const auto& [k, v] : given.items()) merged[k] = v;
  return app::validated(group, merged);
}

void addSettingOptions(CLI::App* cmd, std::string_view group, std::initializer_list<std::string_view> names,
                       SettingOptions& out) {
  out.group = std::string(group);
  for (std::string_view name : names) {
    const app::SettingSpec& spec = app::settingSpec(group, name);
    const std::string flag = spec.cliFlag();
    if (spec.type == app::SettingType::Bool) {
      cmd->add_flag_function(flag + ",!--no-" + flag.substr(2),
                             [&out, &spec](std::int64_t count) { out.given[spec.name] = count > 0; }, helpOf(spec));
      continue;
    }
    CLI::Option* o = cmd->add_option_function<std::string>(
        flag, [&out, &spec](const std::string& text) { out.given[spec.name] = app::parseSettingText(spec, text); },
        helpOf(spec));
    if (spec.type == app::SettingType::Choice) {
      std::string all;
      for (const auto& c : spec.choices) all += (all.empty() ? "" : "|") + c;
      o->type_name(all);
    }
  }
}

void addMeshOptions(CLI::App* cmd, SettingOptions& out) {
  addSettingOptions(cmd, app::kReconstruction,
                    {"epsilon", "epsilon_rel", "max_triangles", "progressive", "simplify", "mesher", "split_test", "tets",
                     "keep_no_data", "triangulation"},
                    out);
}

std::string flagOf(const std::string& name) {
  for (const auto& s : app::schema())
    if (s.name == name) return s.cliFlag();
  std::string f = name;
  for (char& c : f)
    if (c == '_') c = '-';
  return "--" + f;
}

} // namespace splinewave::cli
