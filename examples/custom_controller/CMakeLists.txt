# An out-of-tree program that uses an installed ukemi (docs/library.md): it registers its own
# controller, runs scenes/front_fall.fall with it and writes the standard outputs.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/ukemi/is/installed && cmake --build build
#   build/custom_controller [SCENE] [OUT_DIR]
cmake_minimum_required(VERSION 3.25)
project(custom_controller LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(ukemi 0.1 REQUIRED)

add_executable(custom_controller main.cc crouch_on_tilt.cc)
target_compile_options(custom_controller PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(custom_controller PRIVATE ukemi::ukemi)
# The scene that ships with ukemi, in its data folder (ukemi_DATA_DIR, from ukemiConfig.cmake).
target_compile_definitions(custom_controller PRIVATE
  DEFAULT_SCENE="${ukemi_DATA_DIR}/scenes/front_fall.fall")
