# Tests of plot/: the PNG is valid (chunks, CRCs, IHDR) and of the stated size, and known data
# land on the computed pixels.
find_package(ZLIB REQUIRED)
add_executable(plot_tests plot_test.cc)
target_link_libraries(plot_tests PRIVATE ukemi_plot ZLIB::ZLIB GTest::gtest_main ukemi_warnings)
gtest_discover_tests(plot_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;plot")
