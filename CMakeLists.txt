# RoboDojo — top level: options, dependencies, then the tree in dependency order.
cmake_minimum_required(VERSION 3.22)
project(RoboDojo VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DOJO_WERROR "Treat compiler warnings as errors" OFF)
option(DOJO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DOJO_BUILD_GUI "Build the Qt studio (widgets/ and the GUI parts of app/)" ON)
option(DOJO_BUILD_TESTS "Build the test suite" ON)
option(DOJO_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; libraries instrumented with ASan+UBSan)" OFF)
option(DOJO_NATIVE "Optimize for this machine's CPU (AVX2/FMA for Eigen); the project always builds where it runs" ON)

# Compiler cache when present: rebuilds after a branch switch take seconds.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

if(DOJO_NATIVE)
  add_compile_options(-march=native)
endif()

# Warnings for our own code.
add_library(dojo_warnings INTERFACE)
target_compile_options(dojo_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-unused-parameter -Wno-missing-field-initializers
  # GCC 12 reports false -Wrestrict and -Wmaybe-uninitialized warnings inside libstdc++ and Eigen
  # (clang has neither warning and would warn about the unknown flags).
  "$<$<CXX_COMPILER_ID:GNU>:-Wno-restrict;-Wno-maybe-uninitialized>")
if(DOJO_WERROR)
  target_compile_options(dojo_warnings INTERFACE -Werror)
endif()
# `bash scripts/dojo sanitize` builds with this (clang, no GUI). Undefined behaviour is fatal like
# an ASan finding, so a test cannot pass with a UBSan report in its log.
if(DOJO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()

# `bash scripts/dojo fuzz` builds with this in build-fuzz/ (clang, no GUI, no tests): every library gets
# libFuzzer's coverage hooks and the sanitizers; only the targets in tests/fuzz link the fuzzer's main.
if(DOJO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DOJO_FUZZ needs clang (CXX=clang++): libFuzzer is part of clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -gline-tables-only)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Bullet REQUIRED)
find_package(box2d 2.4 CONFIG REQUIRED)  # lunar_lander only (linked to dojo_scenes)
find_package(Threads REQUIRED)
# ONNX model export (core/train/onnx_*): Debian's libonnx-dev protos over libprotobuf.
find_package(Protobuf REQUIRED)
find_package(ONNX CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
# URDF robots (core/sim/urdf_*): liburdfdom parses, tinyxml2 finds line numbers, assimp reads meshes.
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
pkg_check_modules(CONSOLE_BRIDGE REQUIRED IMPORTED_TARGET console_bridge)
find_package(assimp REQUIRED)

if(DOJO_BUILD_GUI)
  find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets PrintSupport Svg Test)
  find_package(QCustomPlotQt6 REQUIRED)
endif()

add_subdirectory(core)
add_subdirectory(scenes)
if(DOJO_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

if(DOJO_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(DOJO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
