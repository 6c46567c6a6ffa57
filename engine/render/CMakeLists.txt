# engine/render: headless OpenGL (EGL) videos and snapshots of recorded runs (docs/video.md).
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)

add_library(ukemi_render
  camera_view.cc
  egl_context.cc
  ffmpeg_pipe.cc
  frame_composer.cc
  frame_schedule.cc
  mesh_cache.cc
  scene_programs.cc
  scene_renderer.cc
  tessellation.cc
  video.cc
)
target_include_directories(ukemi_render PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_render
  PUBLIC ukemi_engine ukemi_image Eigen3::Eigen
  PRIVATE ukemi_warnings OpenGL::OpenGL OpenGL::EGL)
