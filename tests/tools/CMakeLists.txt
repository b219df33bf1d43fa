tessera_add_gtest(tessera_tool_support_tests
  SOURCES tool_support_test.cpp
  LIBS tessera_tool_support)
tessera_add_gtest(tessera_bad_input_tests
  SOURCES bad_input_test.cpp
  LIBS "")
# `tessera mse` against oiiotool --diff, its errors, and msecurve shards on GNU parallel.
if(TARGET tessera::renderer)
  add_test(NAME error_measurement_cli
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/error_measurement_test.sh $<TARGET_FILE:tessera>
                   ${PROJECT_SOURCE_DIR}/tests/renderer/data/room.gltf)
  set_tests_properties(error_measurement_cli PROPERTIES TIMEOUT 300 LABELS "tools")
endif()
# The image module: found beside the command and installed; missing or broken, one line.
if(TARGET tessera::pointsets AND TARGET tessera::renderer)
  add_test(NAME image_module_cli
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/image_module_test.sh $<TARGET_FILE:tessera>
                   ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/image_module)
  set_tests_properties(image_module_cli PROPERTIES TIMEOUT 300 LABELS "tools")
endif()
