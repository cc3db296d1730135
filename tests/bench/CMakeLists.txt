# Google Benchmark programs (speed targets live here, never in tests).
find_package(benchmark REQUIRED)
file(GLOB SPLINEWAVE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${SPLINEWAVE_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE splinewave_core benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE SPLINEWAVE_SAMPLE_DATA_DIR="${SPLINEWAVE_SAMPLE_DATA_DIR}")
endforeach()
# The terrain benchmark compares against OpenMesh's quadric decimater (OpenMesh Tools library).
if(TARGET terrain_mesh_bench AND TARGET OpenMeshTools)
  target_link_libraries(terrain_mesh_bench PRIVATE OpenMeshTools)
endif()
