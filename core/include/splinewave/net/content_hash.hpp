// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// SHA-256 (OpenSSL) as lowercase hex: cache file names of the client and the content-addressed
/// names of the server's region-of-interest streams.
#include <string>
#include <string_view>

namespace splinewave::net {

/// SHA-256 of \p bytes as 64 lowercase hex digits. Throws Error only if OpenSSL fails.
std::string sha256Hex(std::string_view bytes);

} // namespace splinewave::net
