# Reusable Qt views over core data (viewport, plots, parameter panels, ...). They see scenes and
# algorithms only through core's interfaces and registries. Sources are globbed per subfolder.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
file(GLOB widget_sources CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*/*.h ${CMAKE_CURRENT_SOURCE_DIR}/*/*.qrc)
if(widget_sources)
  add_library(dojo_widgets STATIC ${widget_sources})
  target_include_directories(dojo_widgets PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(dojo_widgets
    PUBLIC dojo_env dojo_params dojo_train dojo_sim Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::PrintSupport Qt6::Svg
           QCustomPlotQt6::QCustomPlotQt6
    PRIVATE dojo_warnings)
endif()
