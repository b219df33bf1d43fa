# The `tessera` command: one executable, one source file per subcommand family, on top of a
# small support library (progress line, atomic files, images, plots) that tests reuse.
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
include(${PROJECT_SOURCE_DIR}/cmake/TesseraOpenImageIO.cmake)

add_library(tessera_tool_support STATIC cli_parse.cpp limits.cpp messages.cpp progress.cpp
                                        file_output.cpp image_output.cpp plot.cpp image_error.cpp
                                        curves.cpp curves_report.cpp)
# -iquote, not -I: tools/limits.h must not stand in for the system's <limits.h> (which
# <climits> includes, e.g. from Boost) in anything that includes the tools' headers.
target_compile_options(tessera_tool_support PUBLIC "-iquote${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tessera_tool_support PUBLIC tessera::imageio CLI11::CLI11 Threads::Threads)
tessera_set_warnings(tessera_tool_support)

set(TESSERA_TOOL_SOURCES main.cpp tiling_command.cpp packing_command.cpp samplers_command.cpp
                         mse_command.cpp film_point_cache.cpp)
set(TESSERA_TOOL_LIBS tessera_tool_support tessera::tiling tessera::samplers CLI11::CLI11)
set(TESSERA_TOOL_DEFS "")
# CaDiCaL (Debian libcadical-dev, no CMake config) for `tessera tiling pack --method sat`.
find_path(CADICAL_INCLUDE_DIR cadical.hpp REQUIRED)
find_library(CADICAL_LIBRARY cadical REQUIRED)
list(APPEND TESSERA_TOOL_SOURCES packing_sat.cpp pruned_packing_sat.cpp)
list(APPEND TESSERA_TOOL_LIBS ${CADICAL_LIBRARY})
# Commands of optional components: compiled when the component is built (and the command
# written); main.cpp registers what was compiled.
macro(tessera_optional_command source define)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${source})
    list(APPEND TESSERA_TOOL_SOURCES ${source})
    list(APPEND TESSERA_TOOL_DEFS ${define}=1)
  endif()
endmacro()
if(TARGET tessera::pointsets)
  tessera_optional_command(points_command.cpp TESSERA_HAVE_POINTS_COMMAND)
  tessera_optional_command(tileset_command.cpp TESSERA_HAVE_TILESET_COMMAND)
  list(APPEND TESSERA_TOOL_LIBS tessera::pointsets)
  list(APPEND TESSERA_TOOL_DEFS TESSERA_HAVE_POINTSETS=1)
endif()
if(TARGET tessera::textures)
  tessera_optional_command(texture_command.cpp TESSERA_HAVE_TEXTURE_COMMAND)
  list(APPEND TESSERA_TOOL_SOURCES texture_viewer.cpp)
  list(APPEND TESSERA_TOOL_LIBS tessera::textures)
endif()
if(TARGET tessera::renderer)
  list(APPEND TESSERA_TOOL_SOURCES render_setup.cpp)
  tessera_optional_command(render_command.cpp TESSERA_HAVE_RENDER_COMMAND)
  tessera_optional_command(msecurve_command.cpp TESSERA_HAVE_MSECURVE_COMMAND)
  tessera_optional_command(zoneplate_command.cpp TESSERA_HAVE_ZONEPLATE_COMMAND)
  if(TARGET tessera::textures)
    tessera_optional_command(texture_filtering.cpp TESSERA_HAVE_TEXTURE_FILTERING_COMMAND)
  endif()
  list(APPEND TESSERA_TOOL_LIBS tessera::renderer)
endif()

add_executable(tessera ${TESSERA_TOOL_SOURCES})
if(TARGET tessera::textures)
  find_package(TBB REQUIRED)
  target_link_libraries(tessera PRIVATE TBB::tbb)
endif()
target_link_libraries(tessera PRIVATE ${TESSERA_TOOL_LIBS})
target_include_directories(tessera SYSTEM PRIVATE ${CADICAL_INCLUDE_DIR})
target_compile_definitions(tessera PRIVATE ${TESSERA_TOOL_DEFS}
  TESSERA_DATA_DIR="${TESSERA_DATA_DIR}")
tessera_set_warnings(tessera)
install(TARGETS tessera RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
