# Tests mirror the tree. Each folder becomes one GoogleTest executable; tests are found by
# gtest_discover_tests and labelled: unit by default, slow for tests named *Slow*, bench in bench/.
include(GoogleTest)

# Absolute source paths reach the tests as compile definitions. They are set only on the sources
# that use them (directly or through a test header that does), so every other object file is the
# same in any checkout and the compiler cache shares it between clones (CI builds a fresh clone).
file(GLOB_RECURSE dojo_test_headers ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
function(dojo_path_definitions target)
  get_target_property(sources ${target} SOURCES)
  foreach(source ${sources})
    file(READ ${source} text)
    foreach(definition ${ARGN})
      string(REGEX REPLACE "=.*" "" macro "${definition}")
      set(needed OFF)
      string(FIND "${text}" "${macro}" at)
      if(at GREATER -1)
        set(needed ON)
      endif()
      # A test header that uses the macro passes the need on to the sources including it.
      foreach(header ${dojo_test_headers})
        file(READ ${header} header_text)
        string(FIND "${header_text}" "${macro}" in_header)
        get_filename_component(header_name ${header} NAME)
        string(FIND "${text}" "${header_name}\"" included)
        if(in_header GREATER -1 AND included GREATER -1)
          set(needed ON)
        endif()
      endforeach()
      if(needed)
        set_property(SOURCE ${source} TARGET_DIRECTORY ${target} APPEND PROPERTY COMPILE_DEFINITIONS "${definition}")
      endif()
    endforeach()
  endforeach()
endfunction()

function(dojo_test_folder name folder labels)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main dojo_warnings)
  dojo_path_definitions(${name} DOJO_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/testdata"
                        DOJO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Tests whose name contains "Slow" get the slow label, the rest the folder's labels; DISABLED_
  # tests (long checks run by hand) are left out.
  gtest_discover_tests(${name} TEST_FILTER "-*Slow*" PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
  gtest_discover_tests(${name} TEST_FILTER "*Slow*-*DISABLED_*" PROPERTIES LABELS "slow" TIMEOUT 300 DISCOVERY_TIMEOUT 60)
endfunction()

# Core tests link core libraries only, so the linker itself proves core/ needs nothing from scenes/;
# they use tiny test envs and test-only catalogs. Tests that need real scenes live in integration/.
dojo_test_folder(test_core_base core/base unit dojo_base)
dojo_test_folder(test_core_params core/params unit dojo_params)
dojo_test_folder(test_core_env core/env unit dojo_env)
dojo_test_folder(test_core_nn core/nn unit dojo_nn)
dojo_test_folder(test_core_sim core/sim unit dojo_sim)
dojo_test_folder(test_core_rl core/rl unit dojo_rl)
dojo_test_folder(test_core_train core/train unit dojo_train)
dojo_test_folder(test_scenes scenes unit dojo_scenes dojo_train)
dojo_test_folder(test_integration "integration/*" unit dojo_train dojo_scenes)
dojo_test_folder(test_cli cli unit dojo_cli)
dojo_test_folder(test_alloc alloc unit dojo_train dojo_scenes)

# core/ includes nothing from scenes/, widgets/ or app/ (scripts/check_core_includes.sh).
add_test(NAME structure.core_includes COMMAND sh ${PROJECT_SOURCE_DIR}/scripts/check_core_includes.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(structure.core_includes PROPERTIES LABELS unit)

# The CLI's end-to-end tests call the real binary.
if(TARGET test_cli)
  add_dependencies(test_cli robodojo)
  dojo_path_definitions(test_cli DOJO_ROBODOJO_BIN="$<TARGET_FILE:robodojo>")
endif()

# Benchmarks are plain programs printing tables; registered with the bench label only.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
foreach(source ${bench_sources})
  get_filename_component(stem ${source} NAME_WE)
  # The studio benchmark needs the GUI build (and Xvfb for its viewport figures).
  if(stem STREQUAL "bench_studio" AND NOT TARGET dojo_studio)
    continue()
  endif()
  add_executable(${stem} ${source})
  target_link_libraries(${stem} PRIVATE dojo_cli dojo_warnings)
  dojo_path_definitions(${stem} DOJO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(stem STREQUAL "bench_studio")
    find_program(XVFB_RUN xvfb-run)
    target_link_libraries(${stem} PRIVATE dojo_studio)
    if(XVFB_RUN)
      add_test(NAME ${stem} COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:${stem}>)
    else()
      add_test(NAME ${stem} COMMAND ${stem})
      set_tests_properties(${stem} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
    endif()
    set_tests_properties(${stem} PROPERTIES LABELS bench TIMEOUT 7200)
    continue()
  endif()
  add_test(NAME ${stem} COMMAND ${stem})
  set_tests_properties(${stem} PROPERTIES LABELS bench TIMEOUT 7200)
endforeach()

# Widget tests: one QtTest executable per tests/widgets/*_test.cpp, label gui. Plain widget tests
# run on the offscreen platform; *_gl_test.cpp files need a real OpenGL context and run under Xvfb.
if(TARGET dojo_widgets)
  find_program(XVFB_RUN xvfb-run)
  file(GLOB widget_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/widgets/*_test.cpp)
  foreach(source ${widget_tests})
    get_filename_component(stem ${source} NAME_WE)
    add_executable(${stem} ${source})
    set_target_properties(${stem} PROPERTIES AUTOMOC ON)
    target_link_libraries(${stem} PRIVATE dojo_widgets Qt6::Test dojo_warnings)
    if(stem MATCHES "^studio_" OR stem STREQUAL "run_browser_test")
      target_link_libraries(${stem} PRIVATE dojo_studio)
    endif()
    dojo_path_definitions(${stem} DOJO_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/testdata"
                          DOJO_ARTIFACT_DIR="${CMAKE_BINARY_DIR}/artifacts")
    if(stem MATCHES "_gl_test$" AND XVFB_RUN)
      add_test(NAME widgets.${stem}
               COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:${stem}>)
    else()
      add_test(NAME widgets.${stem} COMMAND ${stem})
      set_tests_properties(widgets.${stem} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
    endif()
    set_tests_properties(widgets.${stem} PROPERTIES LABELS gui TIMEOUT 120)
  endforeach()
endif()

# Fuzz targets: the regression replayer fuzz.regressions.<kind> (the libFuzzer build is -DDOJO_FUZZ=ON).
if(NOT DOJO_FUZZ)
  add_subdirectory(fuzz)
endif()
