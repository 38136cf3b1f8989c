# The engine: one static library per folder, linked in dependency order. No Qt anywhere below.
# Each folder's sources are picked up by glob so adding a file needs no CMake edit.

function(dojo_core_library name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE dojo_warnings)
endfunction()

dojo_core_library(dojo_base base)
target_link_libraries(dojo_base PUBLIC Eigen3::Eigen Threads::Threads)
# Eigen packs GEMM blocks on the stack up to this size instead of the heap, so products of
# 256-wide layers allocate nothing (glibc returning freed blocks to the OS slows them down).
target_compile_definitions(dojo_base PUBLIC EIGEN_STACK_ALLOCATION_LIMIT=1048576)
# Shipped data (presets, scene files, mazes); $ROBODOJO_RESOURCE_DIR overrides it at run time.
# Only resource_dir.cpp sees the absolute path, so the other objects are the same in any checkout.
set_property(SOURCE base/resource_dir.cpp APPEND PROPERTY COMPILE_DEFINITIONS DOJO_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")

dojo_core_library(dojo_params params)
target_link_libraries(dojo_params PUBLIC dojo_base yaml-cpp)

dojo_core_library(dojo_env env)
target_link_libraries(dojo_env PUBLIC dojo_params)

# Physics: a thin Bullet wrapper. Bullet's headers are SYSTEM includes (their warnings are not ours);
# BulletDynamics holds the Featherstone multibody code in Bullet 3.
dojo_core_library(dojo_sim sim)
target_include_directories(dojo_sim SYSTEM PUBLIC ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR})
target_link_libraries(dojo_sim PUBLIC dojo_params BulletDynamics BulletCollision LinearMath)
# URDF import: liburdfdom (+ console_bridge for its messages), tinyxml2 for lines, assimp for meshes.
target_link_libraries(dojo_sim PRIVATE PkgConfig::URDFDOM PkgConfig::TINYXML2 PkgConfig::CONSOLE_BRIDGE assimp::assimp)

dojo_core_library(dojo_nn nn)
target_link_libraries(dojo_nn PUBLIC dojo_base)

# Learners: the shared bases plus one folder per algorithm, in one library.
file(GLOB rl_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rl/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/rl/*/*.cpp)
add_library(dojo_rl STATIC ${rl_sources})
target_include_directories(dojo_rl PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dojo_rl PUBLIC dojo_env dojo_nn PRIVATE dojo_warnings)

dojo_core_library(dojo_train train)
target_link_libraries(dojo_train PUBLIC dojo_rl dojo_env PkgConfig::ZSTD)
target_link_libraries(dojo_train PRIVATE onnx_proto)
