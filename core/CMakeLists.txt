# The engine, Qt-free, as one static library per dependency set (docs/ARCHITECTURE.md):
#   splinewave_codec     grid wavelet oracle codec compress stream constraint util   Eigen, zlib
#   splinewave_io        io (GDAL rasters, NIfTI, NRRD, MetaImage, DICOM, raw)        GDAL, NIfTI, GDCM
#   splinewave_geometry  mesh implicit parametric                                     OpenMesh, TetGen
#   splinewave_net       net (HTTP range client, `serve`)                            libcurl, libmicrohttpd
#   splinewave_app       app: the pipeline assembled once, the settings schema        all of the above
# splinewave_core is an interface target linking all of them. Areas include only areas of their
# own or a lower target (tests/layering_test.py checks it); the folder is the namespace
# (core/src/wavelet -> splinewave::wavelet), one algorithm per file.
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

# The sources of the areas \p ARGN.
function(splinewave_area_sources out)
  set(sources)
  foreach(area ${ARGN})
    file(GLOB_RECURSE s CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${area}/*.cpp)
    list(APPEND sources ${s})
  endforeach()
  set(${out} ${sources} PARENT_SCOPE)
endfunction()

function(splinewave_library name)
  cmake_parse_arguments(L "" "" "AREAS" ${ARGN})
  splinewave_area_sources(sources ${L_AREAS})
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

splinewave_library(splinewave_codec AREAS grid wavelet oracle codec compress stream constraint util)
target_link_libraries(splinewave_codec PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE ZLIB::ZLIB Threads::Threads)

splinewave_library(splinewave_io AREAS io)
target_include_directories(splinewave_io PRIVATE ${SPLINEWAVE_NIFTI_INCLUDE})
set_source_files_properties(src/io/dicom_series.cpp PROPERTIES INCLUDE_DIRECTORIES ${SPLINEWAVE_GDCM_INCLUDE})
target_link_libraries(splinewave_io PUBLIC splinewave_codec
  PRIVATE GDAL::GDAL ZLIB::ZLIB ${SPLINEWAVE_NIFTIIO_LIB} ${SPLINEWAVE_ZNZ_LIB} ${SPLINEWAVE_GDCM_LIBS})

splinewave_library(splinewave_geometry AREAS mesh implicit parametric)
target_include_directories(splinewave_geometry PRIVATE ${SPLINEWAVE_TET_INCLUDE})
target_compile_definitions(splinewave_geometry PRIVATE TETLIBRARY)
target_link_libraries(splinewave_geometry PUBLIC splinewave_codec OpenMeshCore PRIVATE ${SPLINEWAVE_TET_LIB} Threads::Threads)

include(${CMAKE_CURRENT_SOURCE_DIR}/net.cmake) # splinewave_net: libcurl client, libmicrohttpd server

splinewave_library(splinewave_app AREAS app)
target_link_libraries(splinewave_app PUBLIC splinewave_net splinewave_io splinewave_geometry splinewave_codec)

add_library(splinewave_core INTERFACE)
target_link_libraries(splinewave_core INTERFACE splinewave_app splinewave_net splinewave_io splinewave_geometry
                      splinewave_codec)
