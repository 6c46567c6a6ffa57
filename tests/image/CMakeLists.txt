# Tests of image/: the raster (fills clipped, sizes) and the bitmap font (glyph pixels, the
# outline, descenders, metrics).
add_executable(image_tests image_test.cc bitmap_font_test.cc)
target_link_libraries(image_tests PRIVATE ukemi_image GTest::gtest_main ukemi_warnings)
gtest_discover_tests(image_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;image")
