# Images (docs/plots.md): the one RGB raster, the one bitmap font, and the PNG writer.
# No ukemi dependency: the plots, the sweep maps and the renderer's frames and overlays draw on it.
find_package(ZLIB REQUIRED)
add_library(ukemi_image image.cc bitmap_font.cc png_writer.cc)
target_include_directories(ukemi_image PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_image PRIVATE ukemi_warnings ZLIB::ZLIB)
