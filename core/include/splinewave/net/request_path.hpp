// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Mapping a request path onto a file inside the served folder, and nowhere else: `..`, `.`,
/// empty or hidden components, backslashes, NUL bytes and absolute paths are refused before any
/// file system call, and the resolved path (symlinks followed) must still lie inside the folder.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace splinewave::net {

/// The path relative to the served folder for the (already percent-decoded) request path
/// \p path, which must start with '/'; nullopt if it is not a plain path of visible names
/// (any component "", ".", "..", starting with '.', or containing '\\' or NUL; more than 16
/// components or 1024 bytes). Never throws.
std::optional<std::string> safeRelativePath(std::string_view path);

/// \p relative resolved inside \p root (both canonicalised, symlinks followed); nullopt if it
/// does not exist, is not a regular file, or lies outside \p root. Never throws.
std::optional<std::filesystem::path> resolveInside(const std::filesystem::path& root, const std::string& relative);

} // namespace splinewave::net
