# The one QP interface (qp.h) and its backends: our Goldfarb–Idnani dual active-set solver (the
# default) and ALGLIB's dense IPM (a second opinion); qp_io dumps and reads problems.
find_path(ALGLIB_INCLUDE_DIR optimization.h PATH_SUFFIXES libalglib)
find_library(ALGLIB_LIBRARY NAMES alglib)
if(NOT ALGLIB_INCLUDE_DIR OR NOT ALGLIB_LIBRARY)
  message(FATAL_ERROR "ALGLIB not found (optimization.h under include/libalglib, libalglib): "
                      "install the Debian package libalglib-dev")
endif()
if(NOT TARGET alglib)
  add_library(alglib UNKNOWN IMPORTED)
  set_target_properties(alglib PROPERTIES IMPORTED_LOCATION ${ALGLIB_LIBRARY}
                                          INTERFACE_INCLUDE_DIRECTORIES ${ALGLIB_INCLUDE_DIR})
endif()

add_library(ukemi_controller_qp STATIC
  qp.cc
  goldfarb_idnani.cc
  goldfarb_idnani_warm.cc
  alglib_backend.cc
  qp_io.cc
)
target_include_directories(ukemi_controller_qp PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_controller_qp PUBLIC Eigen3::Eigen PRIVATE ukemi_warnings alglib)
