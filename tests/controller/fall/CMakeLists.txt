# The fall controller on hrp4like: robot file, environment, whole-body QP, phases (a World).
add_executable(fall_tests fall_test.cc fall_weights_test.cc)
target_link_libraries(fall_tests PRIVATE ukemi_controller_fall ukemi_dsl ukemi_engine ukemi_warnings
                      GTest::gtest_main)
target_include_directories(fall_tests PRIVATE ${UKEMI_SOURCE_DIR})
target_compile_definitions(fall_tests PRIVATE
  UKEMI_TEST_SOURCE_DIR="${UKEMI_SOURCE_DIR}" UKEMI_TEST_SHARED_DIR="${UKEMI_SHARED_DIR}")
gtest_discover_tests(fall_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;controller")

# hrp4like's kinematics without Simbody (tests/common/kinematic_robot_model.h), for the stages.
add_library(ukemi_test_kinematic_model STATIC ${UKEMI_SOURCE_DIR}/tests/common/kinematic_robot_model.cc)
target_include_directories(ukemi_test_kinematic_model PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_test_kinematic_model PUBLIC ukemi_engine_robot PRIVATE ukemi_warnings)
target_compile_definitions(ukemi_test_kinematic_model PUBLIC
  UKEMI_TEST_SOURCE_DIR="${UKEMI_SOURCE_DIR}" UKEMI_TEST_SHARED_DIR="${UKEMI_SHARED_DIR}")

# ... checked once against the Simbody model.
add_executable(kinematic_model_tests kinematic_robot_model_test.cc)
target_link_libraries(kinematic_model_tests PRIVATE ukemi_test_kinematic_model ukemi_engine
                      ukemi_warnings GTest::gtest_main)
gtest_discover_tests(kinematic_model_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;controller")

# The stages, each on its own, and the whole controller on the kinematic model: no Simbody
# (fall_stage_tests links neither ukemi_engine nor SimTK; the ldd test below checks the latter).
add_executable(fall_stage_tests
  detection_stage_test.cc reshaping_stage_test.cc impact_stage_test.cc compliance_stage_test.cc
  preview_stage_test.cc rest_stage_test.cc fall_controller_stages_test.cc)
target_link_libraries(fall_stage_tests PRIVATE ukemi_controller_fall ukemi_test_kinematic_model
                      ukemi_warnings GTest::gtest_main)
gtest_discover_tests(fall_stage_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;controller")
add_test(NAME controller.fall_stage_tests_load_no_simbody
         COMMAND sh -c "! ldd $<TARGET_FILE:fall_stage_tests> | grep SimTK")
set_tests_properties(controller.fall_stage_tests_load_no_simbody PROPERTIES LABELS "layout")

# The gain strategies on a short drop, through the public API (a World per run).
add_executable(gain_strategies_tests gain_strategies_test.cc)
target_link_libraries(gain_strategies_tests PRIVATE ukemi::ukemi GTest::gtest_main ukemi_warnings)
target_compile_definitions(gain_strategies_tests PRIVATE UKEMI_SOURCE_DIR="${UKEMI_SOURCE_DIR}")
gtest_discover_tests(gain_strategies_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
# The gain ramp at rest (header-only).
add_executable(gain_ramp_tests gain_ramp_test.cc)
target_link_libraries(gain_ramp_tests PRIVATE ukemi_engine_types ukemi_warnings GTest::gtest_main)
target_include_directories(gain_ramp_tests PRIVATE ${UKEMI_SOURCE_DIR})
gtest_discover_tests(gain_ramp_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;controller")
