# Images (docs/plots.md): an RGB raster with lines, fills and a bitmap font, and the PNG writer.
# No ukemi dependency: the plots, the sweep maps and the renderer's overlays draw on it.
find_package(ZLIB REQUIRED)
add_library(ukemi_image image.cc png_writer.cc)
target_include_directories(ukemi_image PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_image PRIVATE ukemi_warnings ZLIB::ZLIB)
