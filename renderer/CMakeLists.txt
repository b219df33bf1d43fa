# tessera::renderer — Embree scene, glTF loading, camera, materials, lights, integrators,
# film, image I/O.
find_package(embree 3.13 REQUIRED)
find_package(TBB REQUIRED)
find_package(TinyGLTF REQUIRED)
include(${PROJECT_SOURCE_DIR}/cmake/TesseraOpenImageIO.cmake)
find_package(glm REQUIRED)
file(GLOB TESSERA_RENDERER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(NOT TESSERA_RENDERER_SOURCES)
  return()  # nothing written yet
endif()
add_library(tessera_renderer ${TESSERA_RENDERER_SOURCES})
add_library(tessera::renderer ALIAS tessera_renderer)
target_include_directories(tessera_renderer PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(tessera_renderer PUBLIC tessera::samplers glm::glm
  PRIVATE embree TBB::tbb TinyGLTF::TinyGLTF tessera::imageio)
tessera_set_warnings(tessera_renderer)
