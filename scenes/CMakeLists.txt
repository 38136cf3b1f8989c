# Scenes: one folder each, no Qt. scenes::registerAll (all_scenes.cpp) calls each folder's register function.
file(GLOB scene_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_library(dojo_scenes STATIC ${scene_sources})
target_include_directories(dojo_scenes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dojo_scenes PUBLIC dojo_env dojo_sim PRIVATE dojo_warnings)
# Dynamics must round like numpy's float64 code: never fuse a*b+c into one FMA instruction.
target_compile_options(dojo_scenes PRIVATE -ffp-contract=off)
# Box2D (Debian's 2.4.1) is for lunar_lander; only the scenes library links it.
target_link_libraries(dojo_scenes PRIVATE box2d::box2d)
