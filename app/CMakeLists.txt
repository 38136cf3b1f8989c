# The robodojo executable: CLI subcommands (cli/) and, when built with the GUI, the studio.

# The one catalog (scenes + algorithms) the CLI and the studio share; core/ itself never links scenes/.
add_library(dojo_app_catalog STATIC app_catalog.cpp)
target_include_directories(dojo_app_catalog PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dojo_app_catalog PUBLIC dojo_train dojo_scenes PRIVATE dojo_warnings)

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_library(dojo_cli STATIC ${cli_sources})
target_include_directories(dojo_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dojo_cli PUBLIC dojo_app_catalog dojo_train dojo_scenes CLI11::CLI11 PRIVATE dojo_warnings)

add_executable(robodojo main.cpp)
target_link_libraries(robodojo PRIVATE dojo_cli dojo_warnings)

# The studio (main window, docks, training controller): a library the executable links when the
# GUI is built; main.cpp opens it when no subcommand is given.
if(DOJO_BUILD_GUI)
  file(GLOB studio_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/studio/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/studio/*.h)
  if(studio_sources)
    add_library(dojo_studio STATIC ${studio_sources})
    set_target_properties(dojo_studio PROPERTIES AUTOMOC ON)
    target_include_directories(dojo_studio PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(dojo_studio PUBLIC dojo_app_catalog dojo_widgets dojo_train dojo_scenes PRIVATE dojo_warnings)
    target_link_libraries(robodojo PRIVATE dojo_studio)
    target_compile_definitions(robodojo PRIVATE DOJO_HAS_STUDIO)
  endif()
endif()
