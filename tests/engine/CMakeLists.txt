add_executable(engine_tests
  diagnostic_test.cc
  urdf_loader_test.cc
  published_robot_test.cc
  contact_spheres_test.cc
  contact_test.cc
  world_test.cc
  robot_model_test.cc
)
# Armature physics needs ukemi's patched Simbody (Debian's has none).
if(UKEMI_SIMBODY_RELEASE)
  target_sources(engine_tests PRIVATE armature_test.cc)
endif()
target_link_libraries(engine_tests PRIVATE ukemi_engine ukemi_warnings GTest::gtest_main)
target_include_directories(engine_tests PRIVATE ${UKEMI_SOURCE_DIR})
target_compile_definitions(engine_tests PRIVATE
  UKEMI_TEST_SOURCE_DIR="${UKEMI_SOURCE_DIR}" UKEMI_TEST_SHARED_DIR="${UKEMI_SHARED_DIR}")
gtest_discover_tests(engine_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;engine")

# The armature patch inside Simbody (C++17: Simbody's headers; only with ukemi's Release
# Simbody, which has the patch).
if(UKEMI_SIMBODY_RELEASE)
  add_executable(armature_operator_tests armature_operator_test.cc)
  set_target_properties(armature_operator_tests PROPERTIES CXX_STANDARD 17)
  target_link_libraries(armature_operator_tests PRIVATE ukemi_warnings SimTKsimbody SimTKmath
                        SimTKcommon GTest::gtest_main)
  get_target_property(_simbody_inc SimTKcommon INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(armature_operator_tests SYSTEM PRIVATE ${_simbody_inc})
  gtest_discover_tests(armature_operator_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;engine")
else()
  message(STATUS "armature_operator_tests not built: Debian's Simbody has no armature")
endif()

# SimbodyRobotModel's queries against Simbody's own calls: includes Simbody, so C++17 like the
# engine's Simbody files (engine/CMakeLists.txt), NDEBUG as Simbody's build has it.
add_executable(simbody_model_tests simbody_robot_model_test.cc)
set_target_properties(simbody_model_tests PROPERTIES CXX_STANDARD 17)
if(NOT UKEMI_SIMBODY_RELEASE)
  target_compile_options(simbody_model_tests PRIVATE -UNDEBUG)
endif()
target_link_libraries(simbody_model_tests PRIVATE ukemi_engine ukemi_warnings SimTKsimbody SimTKmath
                      SimTKcommon GTest::gtest_main)
target_include_directories(simbody_model_tests PRIVATE ${UKEMI_SOURCE_DIR})
get_target_property(_simbody_inc SimTKcommon INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(simbody_model_tests SYSTEM PRIVATE ${_simbody_inc})
target_compile_definitions(simbody_model_tests PRIVATE
  UKEMI_TEST_SOURCE_DIR="${UKEMI_SOURCE_DIR}" UKEMI_TEST_SHARED_DIR="${UKEMI_SHARED_DIR}")
gtest_discover_tests(simbody_model_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;engine")
