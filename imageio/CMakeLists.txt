# tessera::imageio — image files through OpenImageIO, loaded on first use (see image_io.h):
#   tessera::imageio         the loader that programs link (no OpenImageIO; EXR files are
#                            written here with OpenEXR);
#   tessera-imageio.so       the module with the OpenImageIO code, dlopen()ed by the loader,
#                            beside the tessera command in the build tree, and in
#                            <libdir>/tessera when installed;
#   tessera::imageio_linked  the same code linked in (tests and benchmarks, which then need
#                            no module file).
include(${PROJECT_SOURCE_DIR}/cmake/TesseraOpenImageIO.cmake)
set(TESSERA_IMAGEIO_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/tessera)
# The module's directory as the installed executable sees it (e.g. ../lib/tessera).
file(RELATIVE_PATH _tessera_imageio_reldir ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_LIBDIR}/tessera)
set(_tessera_imageio_defs TESSERA_VERSION="${PROJECT_VERSION}"
    TESSERA_IMAGEIO_MODULE_NAME="tessera-imageio.so"
    TESSERA_IMAGEIO_INSTALL_RELDIR="${_tessera_imageio_reldir}")

add_library(tessera_imageio_module MODULE src/oiio_module.cpp)
set_target_properties(tessera_imageio_module PROPERTIES OUTPUT_NAME tessera-imageio PREFIX ""
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tools)  # beside the tessera command
target_include_directories(tessera_imageio_module PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(tessera_imageio_module PRIVATE ${_tessera_imageio_defs})
target_link_libraries(tessera_imageio_module PRIVATE OpenImageIO::OpenImageIO)
target_link_options(tessera_imageio_module PRIVATE -Wl,--no-undefined)
tessera_set_warnings(tessera_imageio_module)
install(TARGETS tessera_imageio_module LIBRARY DESTINATION ${TESSERA_IMAGEIO_INSTALL_DIR})

find_package(OpenEXR 3.1 CONFIG REQUIRED)  # EXR writing in the loader (src/exr_output.h)
add_library(tessera_imageio STATIC src/loader.cpp src/exr_output.cpp)
add_library(tessera::imageio ALIAS tessera_imageio)
target_include_directories(tessera_imageio PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_definitions(tessera_imageio PRIVATE ${_tessera_imageio_defs})
target_link_libraries(tessera_imageio PRIVATE ${CMAKE_DL_LIBS} OpenEXR::OpenEXR)
tessera_set_warnings(tessera_imageio)
add_dependencies(tessera_imageio tessera_imageio_module)  # whoever loads it gets it built

add_library(tessera_imageio_linked OBJECT src/oiio_module.cpp)
add_library(tessera::imageio_linked ALIAS tessera_imageio_linked)
target_compile_definitions(tessera_imageio_linked PRIVATE ${_tessera_imageio_defs}
                                                  TESSERA_IMAGEIO_LINKED=1)
target_link_libraries(tessera_imageio_linked PUBLIC tessera_imageio OpenImageIO::OpenImageIO)
tessera_set_warnings(tessera_imageio_linked)

# tessera_link_imageio(TARGET LIBS...): a test or benchmark that links a library doing image
# I/O gets the OpenImageIO code linked in, so it runs without the module file.
function(tessera_link_imageio target)
  foreach(lib IN LISTS ARGN)
    if(lib MATCHES "^(tessera::renderer|tessera::textures|tessera_tool_support)$")
      target_link_libraries(${target} PRIVATE tessera::imageio_linked)
      return()
    endif()
  endforeach()
endfunction()
