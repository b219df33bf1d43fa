# Unit tests (gtest, one executable per library area), CLI tests, regression renders, fuzzers.

# The film-wide point sets of the untiled reference samplers (samplers/film_point_sets.cpp),
# linked into every test that uses the samplers.
add_library(tessera_test_film_points OBJECT samplers/film_point_sets.cpp)
target_link_libraries(tessera_test_film_points PRIVATE tessera::samplers)
target_compile_definitions(tessera_test_film_points PRIVATE
  TESSERA_FILM_POINTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/samplers/data")

# tessera_add_gtest(NAME SOURCES... LIBS libs...): a gtest executable whose tests CTest runs
# one by one. Tests find project data through TESSERA_DATA_DIR / TESSERA_SCENES_DIR.
function(tessera_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  if("${ARG_LIBS}" MATCHES "samplers|renderer")
    target_link_libraries(${name} PRIVATE tessera_test_film_points)
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  if(COMMAND tessera_link_imageio)
    tessera_link_imageio(${name} ${ARG_LIBS})
  endif()
  target_compile_definitions(${name} PRIVATE
    TESSERA_DATA_DIR="${TESSERA_DATA_DIR}" TESSERA_SCENES_DIR="${TESSERA_SCENES_DIR}")
  if(TARGET tessera)  # CLI tests run the command
    # Only the sources that use it get the command's path, so that every other test source
    # compiles to the same command line in the embeddable-only configuration (no command),
    # which ccache then serves from the full build (scripts/ci-embeddable.sh).
    foreach(_source ${ARG_SOURCES})
      file(STRINGS ${_source} _uses REGEX "TESSERA_TOOL" LIMIT_COUNT 1)
      if(_uses)
        set_property(SOURCE ${_source} APPEND PROPERTY COMPILE_DEFINITIONS
                     TESSERA_TOOL="$<TARGET_FILE:tessera>")
      endif()
    endforeach()
  endif()
  tessera_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

foreach(area tools tiling packings samplers)
  if(area STREQUAL "tools" AND NOT TARGET tessera)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
if(TARGET tessera::pointsets AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/pointsets/CMakeLists.txt)
  add_subdirectory(pointsets)
endif()
if(TARGET tessera::textures AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/textures/CMakeLists.txt)
  add_subdirectory(textures)
endif()
foreach(area renderer film)
  if(TARGET tessera::renderer AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
# The Python package (python/, pyproject.toml): a fresh virtual environment, pip install from
# the repository root, pytest comparing with the command's output. Needs python3-venv and
# python3-dev (setup script) and PyPI for the build requirements (nanobind, scikit-build-core).
# The wheel is built without sanitizers, so a sanitizer build does not run it a second time.
if(TARGET tessera AND TARGET tessera::pointsets AND NOT TESSERA_SANITIZE)
  add_test(NAME python_package
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/test-python.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(python_package PROPERTIES TIMEOUT 1800 LABELS python
                       ENVIRONMENT "TESSERA_TOOL=$<TARGET_FILE:tessera>")
endif()
# MSE-curve regression (ctest -L regression): needs the tool and the renderer.
if(TARGET tessera AND TARGET tessera::renderer)
  add_subdirectory(regression)
endif()
if(TESSERA_BUILD_FUZZERS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
