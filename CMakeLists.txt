cmake_minimum_required(VERSION 3.20)
project(tessera VERSION 0.1.0 DESCRIPTION "Corner-tile samplers and a compact path tracer" LANGUAGES CXX)

# Components. The embeddable part (tiling + samplers) needs only the C++ standard library;
# the rest pulls in CGAL, Embree, OpenImageIO, tinygltf and oneTBB.
option(TESSERA_BUILD_POINTSETS "Build tessera::pointsets (needs CGAL)" ON)
option(TESSERA_BUILD_RENDERER "Build tessera::renderer (needs Embree, OpenImageIO, tinygltf, oneTBB)" ON)
option(TESSERA_BUILD_TEXTURES "Build tessera::textures (needs OpenImageIO, oneTBB)" ON)
option(TESSERA_BUILD_TOOLS "Build the tessera command" ON)
option(TESSERA_BUILD_TESTS "Build the tests (GoogleTest, CTest)" ON)
option(TESSERA_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(TESSERA_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(TESSERA_BUILD_PYTHON "Build the Python module (nanobind; pip install . sets it)" OFF)
option(TESSERA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# -fPIC (for the installable static libraries) makes GCC treat every global function as
# interposable, which blocks inlining inside a translation unit; nothing here relies on
# interposition. -fno-plt: calls into shared libraries (libm, Embree) go through the GOT.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-fno-semantic-interposition -fno-plt)
endif()

find_program(TESSERA_CCACHE ccache)
if(TESSERA_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${TESSERA_CCACHE}")
endif()

include(cmake/TesseraWarnings.cmake)
if(TESSERA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(TESSERA_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tessera)
set(TESSERA_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(TESSERA_SCENES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/scenes")

if(TESSERA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(TESSERA_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Dependencies flow one way: tiling <- samplers <- pointsets, renderer <- tools,
# tiling <- textures <- tools.
add_subdirectory(tiling)
add_subdirectory(samplers)
if(TESSERA_BUILD_POINTSETS)
  add_subdirectory(samplers/pointsets)
endif()
# Image files (OpenImageIO), loaded on first use: the renderer, textures and tools read and
# write images through it.
if(TESSERA_BUILD_RENDERER OR TESSERA_BUILD_TEXTURES OR TESSERA_BUILD_TOOLS)
  add_subdirectory(imageio)
endif()
if(TESSERA_BUILD_RENDERER)
  add_subdirectory(renderer)
endif()
if(TESSERA_BUILD_TEXTURES)
  add_subdirectory(tiling/textures)
endif()
if(TESSERA_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(TESSERA_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(TESSERA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(TESSERA_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The installed package: find_package(tessera COMPONENTS tiling samplers [pointsets renderer]).
configure_package_config_file(cmake/tesseraConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/tesseraConfig.cmake
  INSTALL_DESTINATION ${TESSERA_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tesseraConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tesseraConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/tesseraConfigVersion.cmake
        DESTINATION ${TESSERA_CMAKE_INSTALL_DIR})
