# SPDX-License-Identifier: AGPL-3.0-or-later
# splinewave_net — range reading over HTTP (libcurl client) and `splinewave serve` (libmicrohttpd
# server), core/src/net ↔ splinewave::net. Qt-free. Included by core/CMakeLists.txt; uses the
# codec (streams) and io (grids for server-side regions of interest).
find_package(CURL REQUIRED)
find_package(OpenSSL REQUIRED) # SHA-256 of cache keys and content-addressed names
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPLINEWAVE_MHD REQUIRED IMPORTED_TARGET libmicrohttpd)
find_package(Threads REQUIRED)

splinewave_library(splinewave_net AREAS net)
target_link_libraries(splinewave_net PUBLIC splinewave_io splinewave_codec
                      PRIVATE CURL::libcurl OpenSSL::Crypto PkgConfig::SPLINEWAVE_MHD Threads::Threads)
