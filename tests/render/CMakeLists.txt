# Render tests: a tiny hand-built scene rendered at 160x120 and checked against an analytic
# silhouette (stored in data/, regenerate with render_mask_tool, see docs/video.md), MP4 frame
# count and duration read back with ffprobe, and the missing-EGL / missing-ffmpeg messages.
add_library(ukemi_render_test_scene STATIC test_scene.cc mask_oracle.cc)
target_include_directories(ukemi_render_test_scene PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_render_test_scene PUBLIC Eigen3::Eigen PRIVATE ukemi_warnings)

add_executable(render_mask_tool mask_tool.cc)
target_link_libraries(render_mask_tool PRIVATE ukemi_render_test_scene ukemi_warnings)

add_executable(render_test render_test.cc)
target_link_libraries(render_test
  PRIVATE ukemi_render ukemi_render_test_scene ukemi_warnings GTest::gtest GTest::gtest_main)
target_compile_definitions(render_test PRIVATE
  UKEMI_RENDER_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  UKEMI_SHARED_DIR="${UKEMI_SHARED_DIR}")
gtest_discover_tests(render_test PROPERTIES LABELS render TIMEOUT 60)
