# ukemi installed and packaged (docs/library.md): `cmake --install` into a fresh prefix (a
# fixture the other tests share), every public header compiled alone from that prefix,
# examples/custom_controller built and run against it, and the .deb's contents.
# They share the build tree's install step, so they run one at a time.
if(NOT TARGET ukemi)
  return()
endif()
set(_prefix ${CMAKE_BINARY_DIR}/install-test/prefix)
set(_work ${CMAKE_BINARY_DIR}/install-test)

add_test(NAME install.prefix
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${_prefix})
set_tests_properties(install.prefix PROPERTIES
  FIXTURES_SETUP ukemi_installed RESOURCE_LOCK ukemi_install TIMEOUT 300 LABELS install)

get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
add_test(NAME install.headers_compile_alone
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/headers_test.sh ${_prefix} ${CMAKE_CXX_COMPILER}
          "${_eigen_inc}")
set_tests_properties(install.headers_compile_alone PROPERTIES
  FIXTURES_REQUIRED ukemi_installed RESOURCE_LOCK ukemi_install TIMEOUT 300 LABELS install)

add_test(NAME install.custom_controller_example
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/example_test.sh ${_prefix}
          ${UKEMI_SOURCE_DIR}/examples/custom_controller ${_work}/example ${CMAKE_COMMAND}
          ${CMAKE_CURRENT_SOURCE_DIR}/check_summary.cmake)
set_tests_properties(install.custom_controller_example PROPERTIES
  FIXTURES_REQUIRED ukemi_installed RESOURCE_LOCK ukemi_install TIMEOUT 600 LABELS install)

add_test(NAME install.deb
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${CMAKE_BINARY_DIR} ${_work}/deb)
set_tests_properties(install.deb PROPERTIES
  RESOURCE_LOCK ukemi_install TIMEOUT 600 LABELS install)
