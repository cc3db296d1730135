# libFuzzer targets (clang only): scripts/fuzz.sh builds and runs them.
add_executable(stream_decoder_fuzz stream_decoder_fuzz.cpp)
target_link_libraries(stream_decoder_fuzz PRIVATE splinewave_codec)
target_compile_options(stream_decoder_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(stream_decoder_fuzz PRIVATE -fsanitize=fuzzer)
add_executable(make_seeds make_seeds.cpp)
target_link_libraries(make_seeds PRIVATE splinewave_codec)
# The HTTP request (server) and response (client) parsers of splinewave_net, built from their
# own sources (pure code, no libcurl / libmicrohttpd / core needed).
set(SPLINEWAVE_NET_SRC ${CMAKE_SOURCE_DIR}/core/src/net)
add_executable(http_request_fuzz http_request_fuzz.cpp ${SPLINEWAVE_NET_SRC}/http_range.cpp
               ${SPLINEWAVE_NET_SRC}/request_path.cpp ${SPLINEWAVE_NET_SRC}/roi_query.cpp)
add_executable(http_response_fuzz http_response_fuzz.cpp ${SPLINEWAVE_NET_SRC}/http_range.cpp
               ${SPLINEWAVE_NET_SRC}/response_check.cpp)
foreach(target http_request_fuzz http_response_fuzz)
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/core/include)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
