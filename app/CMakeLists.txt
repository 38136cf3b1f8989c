# The robodojo executable: CLI subcommands (cli/) and, when built with the GUI, the studio.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_library(dojo_cli STATIC ${cli_sources})
target_include_directories(dojo_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dojo_cli PUBLIC dojo_train dojo_scenes CLI11::CLI11 PRIVATE dojo_warnings)
target_compile_definitions(dojo_cli PUBLIC DOJO_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")

add_executable(robodojo main.cpp)
target_link_libraries(robodojo PRIVATE dojo_cli dojo_warnings)
