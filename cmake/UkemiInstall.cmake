# `cmake --install build --prefix DIR` and `cpack -G DEB` (docs/library.md, "Install").
#   DIR/bin/ukemi                                  the tool (finds DIR/share/ukemi by itself)
#   DIR/lib/lib*.a, DIR/lib/cmake/ukemi/           static libraries, ukemiConfig.cmake + version
#   DIR/include/ukemi/{ukemi,engine,dsl}/          the public headers (one include root)
#   DIR/share/ukemi/{robots,scenes}/               data; DIR/share/doc/ukemi/ the docs
#   DIR/lib/ukemi/libSimTK*.so*                    only when Simbody is not the system's
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(UKEMI_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/ukemi)
set(UKEMI_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/ukemi)
set(UKEMI_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/ukemi)
set(UKEMI_INSTALL_PRIVATE_LIBDIR ${CMAKE_INSTALL_LIBDIR}/ukemi)

# The libraries behind ukemi::ukemi, exported as ukemi::<name without the ukemi_ prefix>.
set(_ukemi_libs ukemi_builtin_controllers ukemi_sweep ukemi_plot ukemi_canvas ukemi_report_html ukemi_image
    ukemi_report
    ukemi_expect ukemi_dsl
    ukemi_controller ukemi_controller_fall ukemi_controller_wbc ukemi_controller_tasks
    ukemi_controller_robot
    ukemi_controller_detection ukemi_controller_landing ukemi_controller_singularity
    ukemi_controller_reshaping ukemi_controller_adaptive ukemi_controller_preview
    ukemi_controller_fdqp ukemi_controller_lmpc ukemi_controller_polytopes
    ukemi_controller_gains ukemi_controller_qp ukemi_controller_geometry ukemi_engine
    ukemi_engine_robot ukemi_engine_types)
if(TARGET ukemi_render)
  list(APPEND _ukemi_libs ukemi_render)
endif()
foreach(_lib ${_ukemi_libs})
  string(REGEX REPLACE "^ukemi_" "" _name ${_lib})
  set_target_properties(${_lib} PROPERTIES EXPORT_NAME ${_name})
  # Their CMakeLists give the source tree as include folder; installed, it is the include root.
  set_property(TARGET ${_lib} PROPERTY INTERFACE_INCLUDE_DIRECTORIES
               "$<BUILD_INTERFACE:${UKEMI_SOURCE_DIR}>;$<INSTALL_INTERFACE:${UKEMI_INSTALL_INCLUDEDIR}>")
endforeach()
# Linked privately by the static libraries: exported so that their link interface resolves
# (ukemi::warnings only carries compile options, which consumers do not inherit).
set_target_properties(ukemi_warnings PROPERTIES EXPORT_NAME warnings)

install(TARGETS ukemi_api ${_ukemi_libs} ukemi_warnings EXPORT ukemiTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${UKEMI_INSTALL_INCLUDEDIR})
install(EXPORT ukemiTargets NAMESPACE ukemi:: DESTINATION ${UKEMI_INSTALL_CMAKEDIR})
install(TARGETS ukemi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Public headers: include/ukemi/*.h, the generated version.h, and the plain-data headers of
# the engine and the language they use (docs/library.md lists them). tests/api/headers_test.sh
# compiles each installed header alone, which also proves this list is closed under #include.
set(UKEMI_PUBLIC_DATA_HEADERS
  engine/common/diagnostic.h
  engine/common/error.h
  engine/model/robot_model.h
  engine/robot/robot_description.h
  engine/world/control_hook.h
  engine/world/recording.h
  engine/world/world_spec.h
  engine/render/video_spec.h
  dsl/scenario.h
  dsl/variation.h
  expect/expectation_result.h
  expect/metrics.h
  report/run_report.h
  controller/robot/joint_roles.h
)
install(DIRECTORY ${UKEMI_SOURCE_DIR}/include/ukemi DESTINATION ${UKEMI_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
install(FILES ${CMAKE_BINARY_DIR}/include/ukemi/version.h
        DESTINATION ${UKEMI_INSTALL_INCLUDEDIR}/ukemi)
foreach(_h ${UKEMI_PUBLIC_DATA_HEADERS})
  get_filename_component(_dir ${_h} DIRECTORY)
  install(FILES ${UKEMI_SOURCE_DIR}/${_h} DESTINATION ${UKEMI_INSTALL_INCLUDEDIR}/${_dir})
endforeach()

# Data and docs. The scenes reach their robots by relative paths (../../robots/...), so both
# go side by side; JVRC-1 (BSD-2, ../shared/robots) ships with its licence when present.
install(DIRECTORY ${UKEMI_SOURCE_DIR}/robots ${UKEMI_SOURCE_DIR}/scenes
        DESTINATION ${UKEMI_INSTALL_DATADIR})
if(EXISTS ${UKEMI_SHARED_DIR}/robots/jvrc1/urdf)
  install(DIRECTORY ${UKEMI_SHARED_DIR}/robots/jvrc1 DESTINATION ${UKEMI_INSTALL_DATADIR}/robots)
endif()
install(FILES ${UKEMI_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${UKEMI_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}
        FILES_MATCHING PATTERN "*.md")
install(DIRECTORY ${UKEMI_SOURCE_DIR}/examples DESTINATION ${CMAKE_INSTALL_DOCDIR})

# Simbody: the system's (libsimbody-dev) is a Debian dependency; any other (a Release build
# in a prefix of its own, scripts/setup.sh) ships inside the install tree and the .deb, in
# lib/ukemi, found by the tool through its RPATH and by consumers through ukemiConfig.cmake.
get_target_property(_simbody_lib SimTKsimbody LOCATION)
if(_simbody_lib MATCHES "^/(usr/)?lib/")
  set(UKEMI_BUNDLED_SIMBODY OFF)
else()
  set(UKEMI_BUNDLED_SIMBODY ON)
endif()
set(UKEMI_BUNDLED_SIMBODY_FILES "")
if(UKEMI_BUNDLED_SIMBODY)
  install(IMPORTED_RUNTIME_ARTIFACTS SimTKcommon SimTKmath SimTKsimbody
          LIBRARY DESTINATION ${UKEMI_INSTALL_PRIVATE_LIBDIR})
  foreach(_t SimTKcommon SimTKmath SimTKsimbody)
    get_target_property(_loc ${_t} LOCATION)
    get_filename_component(_file ${_loc} NAME)
    list(APPEND UKEMI_BUNDLED_SIMBODY_FILES ${_file})
  endforeach()
  set_target_properties(ukemi PROPERTIES
    INSTALL_RPATH "$ORIGIN/../${UKEMI_INSTALL_PRIVATE_LIBDIR}")
endif()
message(STATUS "ukemi: Simbody ${_simbody_lib} (bundled in the install tree: ${UKEMI_BUNDLED_SIMBODY})")

if(TARGET ukemi_render)
  set(UKEMI_CONFIG_RENDER ON)
else()
  set(UKEMI_CONFIG_RENDER OFF)
endif()
configure_package_config_file(${UKEMI_SOURCE_DIR}/cmake/ukemiConfig.cmake.in
  ${CMAKE_BINARY_DIR}/cmake/ukemiConfig.cmake
  INSTALL_DESTINATION ${UKEMI_INSTALL_CMAKEDIR}
  PATH_VARS UKEMI_INSTALL_DATADIR UKEMI_INSTALL_PRIVATE_LIBDIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/ukemiConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake/ukemiConfig.cmake
              ${CMAKE_BINARY_DIR}/cmake/ukemiConfigVersion.cmake
        DESTINATION ${UKEMI_INSTALL_CMAKEDIR})

# cpack -G DEB (run in the build folder): one package with the tool, the libraries, the
# headers, the data and the docs. Runtime dependencies come from dpkg-shlibdeps; the
# development packages the static libraries and headers need are listed here.
set(CPACK_PACKAGE_NAME ukemi)
set(CPACK_PACKAGE_VENDOR "ukemi")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Simulate humanoid robot falls from scenario files (C++20 library and tool)")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "ukemi maintainers <ukemi@example.org>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(_ukemi_dev_depends "libeigen3-dev, liburdfdom-dev, libassimp-dev, libtinyxml-dev, nlohmann-json3-dev, libfmt-dev, pkg-config, libcgal-dev, libalglib-dev, coinor-libipopt-dev, zlib1g-dev, libcairo2-dev, fonts-dejavu-core")
if(TARGET ukemi_render)
  string(APPEND _ukemi_dev_depends ", libegl-dev, libgl-dev")
endif()
if(UKEMI_BUNDLED_SIMBODY)
  # The bundled libraries need each other and have no RPATH: dpkg-shlibdeps looks for them in
  # this installed path inside the package tree (the tool's $ORIGIN RPATH it resolves itself),
  # so that they count as part of the package, not as the system's libsimbody3.7.
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS
      ${CPACK_PACKAGING_INSTALL_PREFIX}/${UKEMI_INSTALL_PRIVATE_LIBDIR})
else()
  string(APPEND _ukemi_dev_depends ", libsimbody-dev")
endif()
set(CPACK_DEBIAN_PACKAGE_DEPENDS ${_ukemi_dev_depends})
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg, libgl1-mesa-dri")
include(CPack)
