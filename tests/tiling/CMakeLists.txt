# tessera::tiling unit tests.
tessera_add_gtest(tiling_test
  SOURCES tile_set_test.cpp stochastic_coloring_test.cpp deterministic_coloring_test.cpp
          semi_stochastic_coloring_test.cpp scanline_tiling_test.cpp local_repetition_test.cpp
          tile_texture_test.cpp tile_texture_compact_test.cpp pruned_packing_test.cpp
  LIBS tessera::tiling)

# The tessera tiling commands (skipped when the command is not built).
tessera_add_gtest(tiling_command_test SOURCES tiling_command_test.cpp LIBS)
