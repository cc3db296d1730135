# Executables: splinewave (command line) and splinewave-studio (GUI).
find_package(CLI11 REQUIRED)
file(GLOB SPLINEWAVE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(splinewave ${SPLINEWAVE_CLI_SOURCES})
target_link_libraries(splinewave PRIVATE splinewave_core splinewave_net CLI11::CLI11)

if(SPLINEWAVE_BUILD_GUI)
  file(GLOB SPLINEWAVE_STUDIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/studio/*.cpp)
  add_executable(splinewave-studio ${SPLINEWAVE_STUDIO_SOURCES})
  target_link_libraries(splinewave-studio PRIVATE splinewave_ui)
endif()
