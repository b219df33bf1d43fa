find_package(TBB REQUIRED)
tessera_add_gtest(tessera_pointsets_tests
  SOURCES generators_test.cpp metrics_test.cpp optimizers_test.cpp post_test.cpp io_test.cpp
          cli_test.cpp tile_set_test.cpp tileset_cli_test.cpp
  LIBS tessera::pointsets TBB::tbb)
if(TARGET tessera)
  add_dependencies(tessera_pointsets_tests tessera)  # cli_test.cpp runs it (skipped without it)
endif()
if(TESSERA_SANITIZE)
  # Under ASan the builder's CGAL runs some 10-100x slower (its allocations): the tile-set
  # tests build smaller sets there, through the same code (tile_set_test.cpp,
  # tileset_cli_test.cpp; the release stage runs them at full size).
  set_property(SOURCE tile_set_test.cpp tileset_cli_test.cpp APPEND PROPERTY
               COMPILE_DEFINITIONS TESSERA_SANITIZED_TESTS)
endif()
