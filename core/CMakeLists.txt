# splinewave_core — the engine. C++20, no Qt.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(GDAL REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(ZLIB REQUIRED)
find_package(OpenMesh REQUIRED GLOBAL) # public: TriMesh is in the API
find_package(Threads REQUIRED)

# Debian's NIFTI CMake config is broken (points at a missing libznz.so.3.0.0): find by hand.
find_library(SPLINEWAVE_NIFTIIO_LIB niftiio REQUIRED)
find_library(SPLINEWAVE_ZNZ_LIB znz REQUIRED)
find_path(SPLINEWAVE_NIFTI_INCLUDE nifti1_io.h PATH_SUFFIXES nifti REQUIRED)
# GDCM (DICOM): Debian's GDCMConfig.cmake works but warns about 15 missing tool executables on
# every configure; the libraries are found by hand instead.
find_path(SPLINEWAVE_GDCM_INCLUDE gdcmImageReader.h PATH_SUFFIXES gdcm-3.0 REQUIRED)
foreach(lib gdcmMSFF gdcmDSED gdcmCommon gdcmDICT gdcmIOD)
  find_library(SPLINEWAVE_${lib}_LIB ${lib} REQUIRED)
  list(APPEND SPLINEWAVE_GDCM_LIBS ${SPLINEWAVE_${lib}_LIB})
endforeach()
# TetGen has no CMake config.
find_library(SPLINEWAVE_TET_LIB tet REQUIRED)
find_path(SPLINEWAVE_TET_INCLUDE tetgen.h REQUIRED)

# One algorithm per file; the folder is the namespace (core/src/wavelet -> splinewave::wavelet).
file(GLOB_RECURSE SPLINEWAVE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(splinewave_core STATIC ${SPLINEWAVE_CORE_SOURCES})
target_include_directories(splinewave_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${SPLINEWAVE_NIFTI_INCLUDE} ${SPLINEWAVE_TET_INCLUDE})
target_compile_definitions(splinewave_core PRIVATE TETLIBRARY)
set_source_files_properties(src/io/dicom_series.cpp PROPERTIES INCLUDE_DIRECTORIES ${SPLINEWAVE_GDCM_INCLUDE})
target_link_libraries(splinewave_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json OpenMeshCore
  PRIVATE GDAL::GDAL ZLIB::ZLIB ${SPLINEWAVE_NIFTIIO_LIB} ${SPLINEWAVE_ZNZ_LIB}
          ${SPLINEWAVE_TET_LIB} ${SPLINEWAVE_GDCM_LIBS} Threads::Threads)
set_target_properties(splinewave_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
