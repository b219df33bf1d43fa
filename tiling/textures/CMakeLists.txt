# tessera::textures — offline texture tile construction from exemplars (thesis 3.2), packing
# textures, synthesis previews and their measures. Images through tessera::imageio
# (OpenImageIO), never in tessera::tiling.
include(${PROJECT_SOURCE_DIR}/cmake/TesseraOpenImageIO.cmake)
find_package(TBB REQUIRED)
find_package(nlohmann_json REQUIRED)
file(GLOB TESSERA_TEXTURES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(tessera_textures ${TESSERA_TEXTURES_SOURCES})
add_library(tessera::textures ALIAS tessera_textures)
target_include_directories(tessera_textures PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(tessera_textures PUBLIC tessera::tiling
  PRIVATE tessera::imageio TBB::tbb nlohmann_json::nlohmann_json)
tessera_set_warnings(tessera_textures)
