# QP backends on the controller's shape and on the dumped problems (tests/controller/qp/data).
add_executable(qp_bench qp_bench.cc ${UKEMI_SOURCE_DIR}/tests/controller/qp/qp_fixtures.cc)
target_include_directories(qp_bench PRIVATE ${UKEMI_SOURCE_DIR})
target_link_libraries(qp_bench PRIVATE benchmark::benchmark ukemi_controller_qp ukemi_warnings)
target_compile_definitions(qp_bench PRIVATE
  UKEMI_QP_DATA_DIR="${UKEMI_SOURCE_DIR}/tests/controller/qp/data")
