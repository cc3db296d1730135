# SPDX-License-Identifier: AGPL-3.0-or-later
# splinewave_net — range reading over HTTP (libcurl client) and `splinewave serve` (libmicrohttpd
# server), core/src/net ↔ splinewave::net. Qt-free. Included by core/CMakeLists.txt right after
# the core glob: it takes src/net out of splinewave_core's sources and builds them on their own.
find_package(CURL REQUIRED)
find_package(OpenSSL REQUIRED) # SHA-256 of cache keys and content-addressed names
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPLINEWAVE_MHD REQUIRED IMPORTED_TARGET libmicrohttpd)
find_package(Threads REQUIRED)

list(FILTER SPLINEWAVE_CORE_SOURCES EXCLUDE REGEX "/src/net/")
file(GLOB SPLINEWAVE_NET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/net/*.cpp)
add_library(splinewave_net STATIC ${SPLINEWAVE_NET_SOURCES})
target_include_directories(splinewave_net PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(splinewave_net PUBLIC splinewave_core
                      PRIVATE CURL::libcurl OpenSSL::Crypto PkgConfig::SPLINEWAVE_MHD Threads::Threads)
set_target_properties(splinewave_net PROPERTIES POSITION_INDEPENDENT_CODE ON)
