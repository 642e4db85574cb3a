# sitewalk_gui: the console's widgets as a library (so widget tests can link them);
# sitewalk: main.cpp only builds and wires objects.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
add_library(sitewalk_gui STATIC
  main_window.cpp main_window.hpp
  map_scene.cpp map_scene.hpp
  orbit_camera.cpp orbit_camera.hpp
  render_worker.cpp render_worker.hpp
  vtk_scene_renderer.cpp vtk_scene_renderer.hpp
  vtk_view.cpp vtk_view.hpp
)
target_link_libraries(sitewalk_gui PUBLIC sitewalk_ai sitewalk_robot sitewalk_core sitewalk_app_version
                      Qt6::Widgets Qt6::OpenGLWidgets Qt6::Network Qt6::Concurrent
                      VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources VTK::FiltersCore
                      VTK::RenderingCore VTK::RenderingOpenGL2)
target_include_directories(sitewalk_gui PUBLIC ${PROJECT_SOURCE_DIR})
# Registers VTK's OpenGL factory overrides so vtkRenderWindow::New() is a real window.
vtk_module_autoinit(TARGETS sitewalk_gui MODULES VTK::RenderingOpenGL2)
sitewalk_target_options(sitewalk_gui)

add_executable(sitewalk main.cpp)
target_link_libraries(sitewalk PRIVATE sitewalk_gui)
sitewalk_target_options(sitewalk)
install(TARGETS sitewalk RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
