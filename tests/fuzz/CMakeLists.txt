# libFuzzer targets (configure with clang and -DTESSERA_BUILD_FUZZERS=ON): the glTF loading path,
# the packing reader and the point-set reader. Each has a ctest that runs its seed corpus once
# (fuzz_*_seed_corpus); .ci/run (scripts/test.sh) also runs each for a bounded time.
#
# The loader sources are compiled into the fuzzer with -fsanitize=fuzzer,address, and so is
# tinygltf itself (from its header, TINYGLTF_IMPLEMENTATION in tinygltf_impl.cpp) rather than
# Debian's libtinygltf.so, so that the JSON/GLB parsing is instrumented and checked too.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TESSERA_BUILD_FUZZERS needs clang (libFuzzer): configure with "
                      "-DCMAKE_CXX_COMPILER=clang++")
endif()
find_package(TinyGLTF REQUIRED)  # for its header only
include(${PROJECT_SOURCE_DIR}/cmake/TesseraOpenImageIO.cmake)
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(TBB REQUIRED)  # texture.cpp builds MIP levels with tbb::parallel_for
set(TESSERA_FUZZ_FLAGS -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)

set(_renderer ${PROJECT_SOURCE_DIR}/renderer)
add_executable(fuzz_gltf fuzz_gltf.cpp tinygltf_impl.cpp
  ${_renderer}/src/gltf_loader.cpp ${_renderer}/src/corner_tiling_extension.cpp
  ${_renderer}/src/texture.cpp ${_renderer}/src/tangents.cpp)
target_include_directories(fuzz_gltf PRIVATE ${_renderer}/include)
# The same tinygltf configuration in every translation unit that includes its header.
target_compile_definitions(fuzz_gltf PRIVATE TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE)
target_compile_options(fuzz_gltf PRIVATE -g -fsanitize=fuzzer,address,undefined
                                         -fno-sanitize-recover=undefined)
target_link_options(fuzz_gltf PRIVATE -fsanitize=fuzzer,address,undefined)
# tessera::tiling: the scene holds corner-tiling textures (scene.h includes its headers).
target_link_libraries(fuzz_gltf PRIVATE tessera::tiling glm::glm tessera::imageio_linked
                                        nlohmann_json::nlohmann_json TBB::tbb)

# The tile-set reader (tessera::samplers, standard library only); seeds: the shipped sets.
# The reader's source is compiled into the fuzzer so that it is instrumented.
add_executable(fuzz_tileset fuzz_tileset.cpp ${PROJECT_SOURCE_DIR}/samplers/src/point_tile_set.cpp)
target_include_directories(fuzz_tileset PRIVATE ${PROJECT_SOURCE_DIR}/samplers/include)
target_compile_options(fuzz_tileset PRIVATE -g -fsanitize=fuzzer,address,undefined
                                            -fno-sanitize-recover=undefined)
target_link_options(fuzz_tileset PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_tileset PRIVATE tessera::tiling)
add_test(NAME fuzz_tileset_seed_corpus
         COMMAND fuzz_tileset -runs=0 -dict=${CMAKE_CURRENT_SOURCE_DIR}/tileset.dict
                 ${PROJECT_SOURCE_DIR}/data/tilesets)

# A quick regression run over the seed corpus (every seed once); real fuzzing is manual, see
# fuzz_gltf.cpp.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  set(_seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds)
  add_custom_command(OUTPUT ${_seeds}/.stamp
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.py
            ${PROJECT_SOURCE_DIR}/scenes ${_seeds}
    COMMAND ${CMAKE_COMMAND} -E touch ${_seeds}/.stamp
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.py
    COMMENT "Writing the glTF fuzz seed corpus")
  add_custom_target(fuzz_gltf_seeds ALL DEPENDS ${_seeds}/.stamp)
  add_test(NAME fuzz_gltf_seed_corpus
           COMMAND fuzz_gltf -runs=0 -dict=${CMAKE_CURRENT_SOURCE_DIR}/gltf.dict ${_seeds})
  set_tests_properties(fuzz_gltf_seed_corpus PROPERTIES ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp;ASAN_OPTIONS=fast_unwind_on_malloc=0")
endif()

# The packing reader (tessera::tiling's sources, instrumented) and the point-set reader (one
# source of tessera::pointsets, which needs no CGAL).
file(GLOB _tiling_sources ${PROJECT_SOURCE_DIR}/tiling/src/*.cpp)
add_executable(fuzz_packing fuzz_packing.cpp ${_tiling_sources})
target_include_directories(fuzz_packing PRIVATE ${PROJECT_SOURCE_DIR}/tiling/include)
add_executable(fuzz_pointset fuzz_pointset.cpp
  ${PROJECT_SOURCE_DIR}/samplers/pointsets/src/point_set_io.cpp)
target_include_directories(fuzz_pointset PRIVATE ${PROJECT_SOURCE_DIR}/samplers/pointsets/include
  ${PROJECT_SOURCE_DIR}/samplers/include ${PROJECT_SOURCE_DIR}/tiling/include)
foreach(_t fuzz_packing fuzz_pointset)
  target_compile_options(${_t} PRIVATE ${TESSERA_FUZZ_FLAGS})
  target_link_options(${_t} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
# Seeds: the shipped packings; for point sets tests/fuzz/pointset_seeds (with the inputs the
# fuzzer found, kept as regressions).
add_test(NAME fuzz_packing_seed_corpus
         COMMAND fuzz_packing -runs=0 ${PROJECT_SOURCE_DIR}/data/packings
                 ${CMAKE_CURRENT_SOURCE_DIR}/packing_seeds)
add_test(NAME fuzz_pointset_seed_corpus
         COMMAND fuzz_pointset -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/pointset_seeds)
