# Google Benchmark programs, one folder per library area. Not run by the tests.
function(tessera_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
  if(COMMAND tessera_link_imageio)
    tessera_link_imageio(${name} ${ARG_LIBS})
  endif()
  target_compile_definitions(${name} PRIVATE
    TESSERA_DATA_DIR="${TESSERA_DATA_DIR}" TESSERA_SCENES_DIR="${TESSERA_SCENES_DIR}")
  tessera_set_warnings(${name})
endfunction()

foreach(area tiling samplers pointsets renderer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    if((area STREQUAL "pointsets" AND NOT TARGET tessera::pointsets) OR
       (area STREQUAL "renderer" AND NOT TARGET tessera::renderer))
      continue()
    endif()
    add_subdirectory(${area})
  endif()
endforeach()
