# splinewave_ui — Qt6 Widgets + OpenGLWidgets: viewport, panels, project model. Calls the core.
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGL OpenGLWidgets Charts Concurrent)
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
file(GLOB_RECURSE SPLINEWAVE_UI_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/include/*.hpp)
add_library(splinewave_ui STATIC ${SPLINEWAVE_UI_SOURCES} ${CMAKE_SOURCE_DIR}/resources/splinewave.qrc)
target_include_directories(splinewave_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(splinewave_ui PUBLIC splinewave_core splinewave_net Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Charts Qt6::Concurrent)
target_compile_definitions(splinewave_ui PRIVATE SPLINEWAVE_VERSION="${PROJECT_VERSION}")
