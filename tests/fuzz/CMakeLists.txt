# libFuzzer targets (clang only): scripts/fuzz.sh builds and runs them.
add_executable(stream_decoder_fuzz stream_decoder_fuzz.cpp)
target_link_libraries(stream_decoder_fuzz PRIVATE splinewave_codec)
target_compile_options(stream_decoder_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(stream_decoder_fuzz PRIVATE -fsanitize=fuzzer)
add_executable(make_seeds make_seeds.cpp)
target_link_libraries(make_seeds PRIVATE splinewave_codec)
