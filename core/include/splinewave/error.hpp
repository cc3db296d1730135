// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Error types thrown at file and API boundaries. Every message names the file, field or byte
/// offset that was wrong, so a user can act on it. Decoders of untrusted bytes return statuses
/// instead (see codec/, stream/).
#include <cstdint>
#include <stdexcept>
#include <string>

namespace splinewave {

/// Base of every exception the core throws.
class Error : public std::runtime_error {
public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// A file could not be read or written, or its content is malformed. what() starts with the path.
class FileError : public Error {
public:
  FileError(const std::string& path, const std::string& problem)
      : Error(path + ": " + problem), m_path(path) {}
  /// The file the problem is about.
  const std::string& path() const { return m_path; }

private:
  std::string m_path;
};

/// An argument or setting is outside what the algorithm accepts (names the parameter).
class InvalidArgument : public Error {
public:
  explicit InvalidArgument(const std::string& message) : Error(message) {}
};

/// A setting of the schema (app/settings.hpp) is out of range or inconsistent. what() is a
/// sentence for any front end ("quantisation bits must be 2…31, got 40"); setting() is the
/// schema's name ("bits"), which the command line turns into its flag ("--bits: …") and the
/// studio into its widget's label.
class InvalidSetting : public InvalidArgument {
public:
  InvalidSetting(std::string setting, const std::string& message)
      : InvalidArgument(message), m_setting(std::move(setting)) {}
  const std::string& setting() const { return m_setting; }

private:
  std::string m_setting;
};

} // namespace splinewave
