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
  sphere_urdf.cc
)
target_include_directories(engine_bench SYSTEM PRIVATE ${UKEMI_MUJOCO_INCLUDE_DIR})
target_link_libraries(engine_bench PRIVATE
  ukemi_engine ukemi_warnings benchmark::benchmark ${UKEMI_MUJOCO_LIBRARY})
target_compile_definitions(engine_bench PRIVATE UKEMI_BENCH_SOURCE_DIR="${UKEMI_SOURCE_DIR}"
  UKEMI_BENCH_SHARED_DIR="${UKEMI_SHARED_DIR}")

# A correctness check that needs MuJoCo (the benchmark's dependency): the patched Simbody's
# armature against MuJoCo's dof_armature on the same URDF. Runs under CTest.
if(UKEMI_SIMBODY_RELEASE)
  add_executable(armature_vs_mujoco_tests armature_vs_mujoco_test.cc)
  target_include_directories(armature_vs_mujoco_tests SYSTEM PRIVATE ${UKEMI_MUJOCO_INCLUDE_DIR})
  target_link_libraries(armature_vs_mujoco_tests PRIVATE ukemi_engine ukemi_warnings
                        GTest::gtest_main ${UKEMI_MUJOCO_LIBRARY})
  gtest_discover_tests(armature_vs_mujoco_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "engine")
endif()

# engine_study: the measurements behind docs/engine.md (stiff drop beside MuJoCo, integrator
# accuracy on reference scenes), printed as Markdown.
add_executable(engine_study engine_study.cc drop_scenario.cc mujoco_drop.cc sphere_urdf.cc)
target_include_directories(engine_study SYSTEM PRIVATE ${UKEMI_MUJOCO_INCLUDE_DIR})
target_link_libraries(engine_study PRIVATE ukemi_engine ukemi_dsl ukemi_expect ukemi_warnings
                      ${UKEMI_MUJOCO_LIBRARY})
target_compile_definitions(engine_study PRIVATE UKEMI_BENCH_SOURCE_DIR="${UKEMI_SOURCE_DIR}"
  UKEMI_BENCH_SHARED_DIR="${UKEMI_SHARED_DIR}")
