# sitewalk_gui: the console's widgets as a library (so widget tests can link them);
# sitewalk: main.cpp only builds and wires objects.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
add_library(sitewalk_gui STATIC
  app_settings.cpp app_settings.hpp
  background.cpp background.hpp
  camera_feed.cpp camera_feed.hpp
  camera_panel.cpp camera_panel.hpp
  camera_recorder.cpp camera_recorder.hpp
  findings_panel.cpp findings_panel.hpp
  hazard_box_painter.cpp hazard_box_painter.hpp hazard_icon.cpp hazard_icon.hpp
  hazard_state.cpp hazard_state.hpp
  inspection_reader.cpp inspection_reader.hpp
  job_progress.cpp job_progress.hpp
  language.cpp language.hpp
  latency_probe.cpp latency_probe.hpp
  link_factory.cpp link_factory.hpp
  main_window.cpp main_window.hpp
  main_window_session.cpp
  main_window_live.cpp
  main_window_layout.cpp
  map_accumulator.cpp map_accumulator.hpp
  map_scene.cpp map_scene.hpp
  map_view.cpp map_view.hpp floor_plan_view.cpp floor_plan_view.hpp
  mission_control.cpp mission_control.hpp
  media_sources.cpp media_sources.hpp
  mission_panel.cpp mission_panel.hpp
  ollama_probe.cpp ollama_probe.hpp
  orbit_camera.cpp orbit_camera.hpp
  render_worker.cpp render_worker.hpp
  robot_panel.cpp robot_panel.hpp
  saved_map.cpp saved_map.hpp
  settings_dialog.cpp settings_dialog.hpp
  start_dialog.cpp start_dialog.hpp
  status_indicators.cpp status_indicators.hpp
  teleop.cpp teleop.hpp
  theme.cpp theme.hpp
  toolbar_labels.cpp toolbar_labels.hpp
  trace_labels.cpp trace_labels.hpp
  trace_panel.cpp trace_panel.hpp
  verdict.cpp verdict.hpp
  verdict_timeline.cpp verdict_timeline.hpp
  video_import.cpp video_import.hpp
  voxel_layer.cpp voxel_layer.hpp
  vtk_scene_renderer.cpp vtk_scene_renderer.hpp
  vtk_view.cpp vtk_view.hpp
  walk_through.cpp walk_through.hpp
  waypoint_list.cpp waypoint_list.hpp
  webhook_dialog.cpp webhook_dialog.hpp
)
# Qt6::Multimedia (the laptop camera) is checked in cmake/SitewalkDependencies.cmake.
target_link_libraries(sitewalk_gui PUBLIC sitewalk_runtime sitewalk_ai sitewalk_robot sitewalk_core sitewalk_app_version
                      sitewalk_app_common
                      Qt6::Widgets Qt6::OpenGLWidgets Qt6::Network Qt6::Concurrent Qt6::Multimedia
                      VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources VTK::FiltersCore
                      VTK::RenderingCore VTK::RenderingOpenGL2)
target_include_directories(sitewalk_gui PUBLIC ${PROJECT_SOURCE_DIR})
# Registers VTK's OpenGL factory overrides so vtkRenderWindow::New() is a real window.
vtk_module_autoinit(TARGETS sitewalk_gui MODULES VTK::RenderingOpenGL2)
sitewalk_target_options(sitewalk_gui)

# The review engineer's findings editor (app/gui/review) takes the Report dock.
add_subdirectory(review)

# English and Spanish, compiled into the library's resources under :/i18n/: the console's
# words and those of the runtime it drives (its workers speak to the inspector too), and the
# report stage's (ai/stages/analysis_report.cpp), which the runtime passes on.
# `cmake --build <dir> --target update_translations` refreshes the .ts files from the sources.
get_target_property(sitewalk_gui_sources sitewalk_gui SOURCES)
get_target_property(sitewalk_runtime_sources sitewalk_runtime SOURCES)
list(TRANSFORM sitewalk_runtime_sources PREPEND ${PROJECT_SOURCE_DIR}/runtime/)
qt_add_translations(sitewalk_gui
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/sitewalk_en.ts ${PROJECT_SOURCE_DIR}/translations/sitewalk_es.ts
  SOURCES ${sitewalk_gui_sources} ${sitewalk_runtime_sources} ${PROJECT_SOURCE_DIR}/ai/stages/analysis_report.cpp
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}
  LUPDATE_OPTIONS -no-obsolete -locations none)

add_executable(sitewalk main.cpp)
target_link_libraries(sitewalk PRIVATE sitewalk_gui)
sitewalk_target_options(sitewalk)
install(TARGETS sitewalk RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
