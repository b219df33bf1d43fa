# Warnings for the project's own targets (not for third-party headers, which are SYSTEM).
function(tessera_set_warnings target)
  # -Wshadow=local is GCC's (clang builds the fuzz targets).
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
                                           $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>
                                           -Wno-unused-parameter)
endfunction()

# A library of the project: alias tessera::NAME, public headers under NAME/include,
# installed and exported as component NAME of the tessera package.
function(tessera_install_library target component)
  install(TARGETS ${target} EXPORT tessera-${component}-targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT tessera-${component}-targets NAMESPACE tessera::
          FILE tessera-${component}-targets.cmake
          DESTINATION ${TESSERA_CMAKE_INSTALL_DIR})
endfunction()
