# Tests mirror sources: core/src/<area>/x.cpp -> tests/core/<area>/x_test.cpp.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE SPLINEWAVE_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp)
add_executable(splinewave_core_tests ${SPLINEWAVE_CORE_TESTS})
target_link_libraries(splinewave_core_tests PRIVATE splinewave_core GTest::gtest GTest::gtest_main)
target_link_libraries(splinewave_core_tests PRIVATE splinewave_net) # tests/core/net
# VTK's Python bindings (Debian python3-vtk9) live in the system interpreter, not in a pyenv or
# virtualenv one that may come first on PATH: export files are read back with VTK's own reader.
find_program(SPLINEWAVE_VTK_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SPLINEWAVE_VTK_PYTHON)
  find_program(SPLINEWAVE_VTK_PYTHON python3 REQUIRED)
endif()
target_compile_definitions(splinewave_core_tests PRIVATE
  SPLINEWAVE_SAMPLE_DATA_DIR="${SPLINEWAVE_SAMPLE_DATA_DIR}"
  SPLINEWAVE_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test_output"
  SPLINEWAVE_VTK_PYTHON="${SPLINEWAVE_VTK_PYTHON}"
  SPLINEWAVE_VTK_SUMMARY="${CMAKE_CURRENT_SOURCE_DIR}/export/vtk_summary.py")
target_include_directories(splinewave_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test_output)
gtest_discover_tests(splinewave_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Command-line tests (shell scripts run against build/bin/splinewave).
file(GLOB SPLINEWAVE_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.sh)
foreach(script ${SPLINEWAVE_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${script} $<TARGET_FILE:splinewave> ${SPLINEWAVE_SAMPLE_DATA_DIR}
           ${CMAKE_BINARY_DIR}/test_output)
endforeach()

add_subdirectory(net) # real nginx on 127.0.0.1 (CTest fixture)
if(SPLINEWAVE_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(ui)
endif()
if(SPLINEWAVE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The one-way layering of core (areas, targets, no include cycle, no Qt).
add_test(NAME layering COMMAND ${SPLINEWAVE_VTK_PYTHON} ${CMAKE_SOURCE_DIR}/scripts/check_layers.py ${CMAKE_SOURCE_DIR})

# Issue 12's memory bounds: decompress counted by a replaced global operator new (its own
# executable, since the replacement would count every other test's allocations), compress and
# iso as the peak resident size of the command.
add_executable(splinewave_memory_tests ${CMAKE_CURRENT_SOURCE_DIR}/memory/allocation_counter.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/memory/decompress_memory_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/memory/compress_memory_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/memory/iso_memory_test.cpp)
target_link_libraries(splinewave_memory_tests PRIVATE splinewave_core GTest::gtest GTest::gtest_main)
target_compile_definitions(splinewave_memory_tests PRIVATE SPLINEWAVE_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test_output"
  SPLINEWAVE_CLI="$<TARGET_FILE:splinewave>")
add_dependencies(splinewave_memory_tests splinewave) # compress_ and iso_memory_test.cpp run the command
gtest_discover_tests(splinewave_memory_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
