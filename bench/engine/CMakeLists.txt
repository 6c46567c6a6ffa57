# engine_bench: real-time factor of a 1 m drop of hrp4like (ukemi/Simbody), its variants, and
# the same drop in MuJoCo for scale. See docs/benchmarks.md.
# Debian's mujocoConfig.cmake names /usr/include/libqhull_r/, which libmujoco-dev does not
# install (CMake then refuses the target), so link the library by name.
find_library(UKEMI_MUJOCO_LIBRARY NAMES mujoco REQUIRED)
find_path(UKEMI_MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)

add_executable(engine_bench
  engine_bench.cc
  drop_scenario.cc
  mujoco_drop.cc
)
target_include_directories(engine_bench SYSTEM PRIVATE ${UKEMI_MUJOCO_INCLUDE_DIR})
target_link_libraries(engine_bench PRIVATE
  ukemi_engine ukemi_warnings benchmark::benchmark ${UKEMI_MUJOCO_LIBRARY})
target_compile_definitions(engine_bench PRIVATE UKEMI_BENCH_SOURCE_DIR="${UKEMI_SOURCE_DIR}")
