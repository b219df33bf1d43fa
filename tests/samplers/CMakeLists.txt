find_package(Threads REQUIRED)
tessera_add_gtest(samplers_test
  SOURCES low_discrepancy_test.cpp point_tile_set_test.cpp post_process_test.cpp samplers_test.cpp
          splits_options_test.cpp integration_test.cpp tiled_samplers_test.cpp correlation_test.cpp
          reference_samplers_test.cpp
  LIBS tessera::samplers Threads::Threads)
target_compile_definitions(samplers_test PRIVATE
  TESSERA_FILM_POINTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The installed package works outside the tree: build tiling + samplers alone, install, build
# examples/embed against the install and run it.
add_test(NAME samplers_embed_install
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/embed_install_test.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/embed_install)
set_tests_properties(samplers_embed_install PROPERTIES TIMEOUT 300)
