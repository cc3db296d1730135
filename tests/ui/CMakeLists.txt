# GUI tests (QtTest). Each tests/ui/<name>_test.cpp is one executable named ui_<name>_test and one
# ctest test; they need an X display (scripts/test.sh runs ctest under xvfb-run; without a
# DISPLAY, run_with_display.sh starts its own Xvfb). Images that fail a check are written to
# ${CMAKE_BINARY_DIR}/test_output/ui.
find_package(Qt6 REQUIRED COMPONENTS Test)

set(SPLINEWAVE_UI_TEST_OUTPUT ${CMAKE_BINARY_DIR}/test_output/ui)
file(MAKE_DIRECTORY ${SPLINEWAVE_UI_TEST_OUTPUT})

file(GLOB SPLINEWAVE_UI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source ${SPLINEWAVE_UI_TESTS})
  get_filename_component(name ${source} NAME_WE)
  add_executable(ui_${name} ${source})
  set_target_properties(ui_${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(ui_${name} PRIVATE splinewave_ui Qt6::Test)
  target_compile_definitions(ui_${name} PRIVATE
    SPLINEWAVE_SAMPLE_DEM="${SPLINEWAVE_SAMPLE_DATA_DIR}/terrain/jacksboro_fault_dem.tif"
    SPLINEWAVE_TEST_OUTPUT_DIR="${SPLINEWAVE_UI_TEST_OUTPUT}"
    SPLINEWAVE_SAMPLE_DATA_DIR="${SPLINEWAVE_SAMPLE_DATA_DIR}"
    SPLINEWAVE_UI_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/baselines"
    SPLINEWAVE_CLI_BINARY="$<TARGET_FILE:splinewave>"
    SPLINEWAVE_NET_WORK="${CMAKE_BINARY_DIR}/test_output/nginx")
  add_test(NAME ui.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_with_display.sh $<TARGET_FILE:ui_${name}>)
  set_tests_properties(ui.${name} PROPERTIES TIMEOUT 60
                       ENVIRONMENT "QT_QPA_PLATFORM=xcb;XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/test_output/xdg")
endforeach()
# The opt-in MRI measurement (~30 s when SPLINEWAVE_MRI_RESPONSIVENESS=1) runs like the studio
# executable, with its glibc malloc tunables (core/src/util/allocator_tuning.cpp re-executes the
# executables with them; test binaries do not).
set_tests_properties(ui.mri_responsiveness_test PROPERTIES TIMEOUT 300
                     ENVIRONMENT "QT_QPA_PLATFORM=xcb;XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/test_output/xdg;GLIBC_TUNABLES=glibc.malloc.hugetlb=1:glibc.malloc.top_pad=67108864")
# The studio over a slow link needs the real nginx of tests/net (its CTest fixture).
set_tests_properties(ui.network_slow_link_test PROPERTIES FIXTURES_REQUIRED nginx RESOURCE_LOCK nginx_data TIMEOUT 120)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test_output/xdg)
file(CHMOD ${CMAKE_BINARY_DIR}/test_output/xdg DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)

# The executable's command line: screenshot of the DEM, and each way it must fail cleanly.
if(TARGET splinewave-studio)
  add_test(NAME ui.studio_cli
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_with_display.sh bash
                   ${CMAKE_CURRENT_SOURCE_DIR}/studio_cli_test.sh $<TARGET_FILE:splinewave-studio>
                   ${SPLINEWAVE_SAMPLE_DATA_DIR} ${SPLINEWAVE_UI_TEST_OUTPUT})
  set_tests_properties(ui.studio_cli PROPERTIES TIMEOUT 120
                       ENVIRONMENT "QT_QPA_PLATFORM=xcb;XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/test_output/xdg")
endif()
# Compresses the sample DEM at the default target PSNR (seconds on a loaded machine).
set_tests_properties(ui.first_look_test PROPERTIES TIMEOUT 120)
# Plays and exports the sample DEM: near 60 s on a machine shared by several builds.
set_tests_properties(ui.studio_stream_test PROPERTIES TIMEOUT 120)
set_tests_properties(ui.display_lod_test PROPERTIES TIMEOUT 120) # three DEM compressions at PSNR 45 dB
# Compresses a 1.4 M-sample DEM and meshes every sample of it twice (export, reference).
set_tests_properties(ui.large_stream_view_test PROPERTIES TIMEOUT 480)
