// SPDX-License-Identifier: AGPL-3.0-or-later
// SHA-256 through OpenSSL's EVP interface.
#include "splinewave/net/content_hash.hpp"

#include "splinewave/error.hpp"

#include <openssl/evp.h>

namespace splinewave::net {

std::string sha256Hex(std::string_view bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest, &len, EVP_sha256(), nullptr) != 1) throw Error("SHA-256 failed (OpenSSL)");
  static const char* hex = "0123456789abcdef";
  std::string out;
  out.reserve(2 * len);
  for (unsigned int i = 0; i < len; ++i) {
    out += hex[digest[i] >> 4];
    out += hex[digest[i] & 15];
  }
  return out;
}

} // namespace splinewave::net
