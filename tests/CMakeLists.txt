# Tests mirror the tree. Each folder becomes one GoogleTest executable; tests are found by
# gtest_discover_tests and labelled: unit by default, slow for tests named *Slow*, bench in bench/.
include(GoogleTest)

function(dojo_test_folder name folder labels)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main dojo_warnings)
  target_compile_definitions(${name} PRIVATE DOJO_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/testdata"
                                             DOJO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()

dojo_test_folder(test_core_base core/base unit dojo_base)
dojo_test_folder(test_core_params core/params unit dojo_params)
dojo_test_folder(test_core_env core/env unit dojo_env dojo_scenes)
dojo_test_folder(test_core_nn core/nn unit dojo_nn)
dojo_test_folder(test_core_rl core/rl unit dojo_rl dojo_scenes)
dojo_test_folder(test_core_train core/train unit dojo_train dojo_scenes)
dojo_test_folder(test_scenes scenes unit dojo_scenes dojo_rl)
dojo_test_folder(test_cli cli unit dojo_cli)

# The CLI's end-to-end tests call the real binary.
if(TARGET test_cli)
  add_dependencies(test_cli robodojo)
  target_compile_definitions(test_cli PRIVATE DOJO_ROBODOJO_BIN="$<TARGET_FILE:robodojo>")
endif()

# Benchmarks are plain programs printing tables; registered with the bench label only.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
foreach(source ${bench_sources})
  get_filename_component(stem ${source} NAME_WE)
  add_executable(${stem} ${source})
  target_link_libraries(${stem} PRIVATE dojo_cli dojo_warnings)
  add_test(NAME ${stem} COMMAND ${stem})
  set_tests_properties(${stem} PROPERTIES LABELS bench)
endforeach()
