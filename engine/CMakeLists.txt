# engine/: robot description (URDF, meshes) → Simbody world (contact, stops, servos, timeline,
# sensors, recorder) and the model interface the controller sees. Three libraries, so that only
# what simulates links Simbody:
#   ukemi_engine_types  the plain data: diagnostics and errors, RobotDescription, WorldSpec,
#                       Recording, the RobotModel and ControlHook interfaces, and the thread
#                       pool (no dependency but threads)
#   ukemi_engine_robot  URDF (urdfdom, TinyXML) and meshes (assimp) → RobotDescription
#   ukemi_engine        the Simbody world and SimbodyRobotModel (links Simbody)
# The controller links ukemi_engine_types only (tests/controller/link_test.sh checks it).
add_library(ukemi_engine_types
  common/diagnostic.cc
  common/error.cc
  common/thread_pool.cc
  model/robot_model.cc
  robot/robot_description.cc
  robot/kinematic_tree.cc
  world/world_spec.cc
)
target_include_directories(ukemi_engine_types PUBLIC ${UKEMI_SOURCE_DIR})
# Threads: the one thread pool (common/thread_pool.h: the preview's and the batch runs').
find_package(Threads REQUIRED)
target_link_libraries(ukemi_engine_types PUBLIC Eigen3::Eigen Threads::Threads
                      PRIVATE ukemi_warnings)

add_library(ukemi_engine_robot
  robot/urdf_loader.cc
  robot/urdf_prevalidate.cc
  robot/joint_table.cc
  robot/contact_spheres.cc
  robot/package_uri.cc
  robot/mesh_loader.cc
  robot/srdf.cc
  robot/mjcf_armature.cc
)
target_include_directories(ukemi_engine_robot PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_engine_robot
  PUBLIC ukemi_engine_types
  PRIVATE ukemi_warnings urdfdom::urdfdom_model assimp::assimp PkgConfig::TINYXML)

# Simbody 3.7's headers do not compile as C++20 (its index types' operator== becomes ambiguous
# with C++20's rewritten comparisons), so the files that include Simbody are built as C++17 in
# an object library of their own. Their headers (*_internal.h) stay private to engine/.
add_library(ukemi_engine_simbody OBJECT
  world/world.cc
  world/run_loop.cc
  world/servo_force.cc
  world/sphere_contact.cc
  model/simbody_robot_model.cc
)
set_target_properties(ukemi_engine_simbody PROPERTIES CXX_STANDARD 17 POSITION_INDEPENDENT_CODE ON)
# Debian's Simbody is built without NDEBUG, and some of its classes (CacheEntryInfo) have
# debug-only members: including its headers with NDEBUG gives a different layout and crashes.
# Our Release build has NDEBUG like our own code.
if(NOT UKEMI_SIMBODY_RELEASE)
  target_compile_options(ukemi_engine_simbody PRIVATE -UNDEBUG)
endif()
target_include_directories(ukemi_engine_simbody PRIVATE ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_engine_simbody PRIVATE ukemi_warnings Eigen3::Eigen SimTKsimbody SimTKmath SimTKcommon)

add_library(ukemi_engine $<TARGET_OBJECTS:ukemi_engine_simbody>)
target_include_directories(ukemi_engine PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_engine
  PUBLIC ukemi_engine_robot ukemi_engine_types
  PRIVATE ukemi_warnings SimTKsimbody SimTKmath SimTKcommon)
# Simbody's headers are third-party: no warnings from them.
get_target_property(_simbody_inc SimTKcommon INTERFACE_INCLUDE_DIRECTORIES)
if(_simbody_inc)
  target_include_directories(ukemi_engine_simbody SYSTEM PRIVATE ${_simbody_inc})
endif()

if(UKEMI_BUILD_RENDER AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
