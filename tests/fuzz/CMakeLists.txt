# The fuzz targets of tests/fuzz (README.md), one fuzz_<kind>.cpp per input kind, built two ways:
# - with -DDOJO_FUZZ=ON (clang; added by the top CMakeLists.txt): one libFuzzer executable each;
# - in the ordinary and sanitizer test builds (added by tests/CMakeLists.txt): one replayer,
#   test_fuzz_regressions, running every target's entry point on its regression inputs and committed
#   seeds, as the CTest tests fuzz.regressions.<kind>.
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
set(fuzz_names)
foreach(source ${fuzz_sources})
  get_filename_component(name ${source} NAME_WE)
  string(REPLACE "fuzz_" "" kind ${name})
  list(APPEND fuzz_names ${kind})
endforeach()

add_library(dojo_fuzz_support STATIC fuzz_support/fuzz_input.cpp)
target_include_directories(dojo_fuzz_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dojo_fuzz_support PUBLIC dojo_base PRIVATE dojo_warnings)
add_library(dojo_fuzz_model_check STATIC fuzz_support/model_check.cpp)
target_link_libraries(dojo_fuzz_model_check PUBLIC dojo_train PRIVATE dojo_warnings)

# What each target links: the library of its loader (the catalog for those that resolve run configs).
set(fuzz_links_urdf dojo_sim)
set(fuzz_links_scene_file dojo_sim)
set(fuzz_links_maze dojo_scenes)
set(fuzz_links_replay dojo_train)
set(fuzz_links_model_json dojo_fuzz_model_check)
set(fuzz_links_model_onnx dojo_fuzz_model_check)

if(DOJO_FUZZ)
  # libFuzzer executables; `cmake --build build-fuzz --target fuzz_targets` builds them all.
  set(fuzz_executables)
  foreach(kind ${fuzz_names})
    add_executable(fuzz_${kind} fuzz_${kind}.cpp)
    if(NOT DEFINED fuzz_links_${kind})
      set(fuzz_links_${kind} dojo_app_catalog)
    endif()
    target_link_libraries(fuzz_${kind} PRIVATE dojo_fuzz_support ${fuzz_links_${kind}} dojo_warnings)
    target_link_options(fuzz_${kind} PRIVATE -fsanitize=fuzzer)
    list(APPEND fuzz_executables fuzz_${kind})
  endforeach()
  add_custom_target(fuzz_targets DEPENDS ${fuzz_executables})
else()
  # One replayer: each target's entry point renamed to dojoFuzz_<kind>, a table of them generated.
  set(table "")
  foreach(kind ${fuzz_names})
    set_source_files_properties(fuzz_${kind}.cpp PROPERTIES COMPILE_DEFINITIONS
                                LLVMFuzzerTestOneInput=dojoFuzz_${kind})
    string(APPEND table "DOJO_FUZZ_TARGET(${kind})\n")
  endforeach()
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fuzz_target_table.inc "${table}")
  add_executable(test_fuzz_regressions fuzz_support/replay_main.cpp ${fuzz_sources})
  target_include_directories(test_fuzz_regressions PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
  target_link_libraries(test_fuzz_regressions PRIVATE dojo_fuzz_support dojo_fuzz_model_check dojo_app_catalog
                                                      dojo_warnings)
  foreach(kind ${fuzz_names})
    add_test(NAME fuzz.regressions.${kind}
             COMMAND test_fuzz_regressions ${kind} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${kind}
                     ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${kind})
    set_tests_properties(fuzz.regressions.${kind} PROPERTIES LABELS unit TIMEOUT 300)
  endforeach()
endif()
