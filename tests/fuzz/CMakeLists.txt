# libFuzzer targets, one per input kind (fuzz_<kind>.cpp), built only with -DDOJO_FUZZ=ON (clang).
# Each links the library whose loader it calls; the fuzz targets get libFuzzer's main.
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
add_library(dojo_fuzz_support STATIC fuzz_support/fuzz_input.cpp fuzz_support/model_check.cpp)
target_include_directories(dojo_fuzz_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dojo_fuzz_support PUBLIC dojo_train PRIVATE dojo_warnings)
foreach(source ${fuzz_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE dojo_fuzz_support dojo_app_catalog dojo_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
# Every fuzz target, for `cmake --build build-fuzz --target fuzz_targets` (scripts/dojo fuzz).
set(fuzz_names)
foreach(source ${fuzz_sources})
  get_filename_component(name ${source} NAME_WE)
  list(APPEND fuzz_names ${name})
endforeach()
add_custom_target(fuzz_targets DEPENDS ${fuzz_names})
