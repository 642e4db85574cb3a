# The console's widget and screenshot tests (need an X display for VTK: run under xvfb-run).
# Screenshots land in ${SITEWALK_BINARY_DIR}/artifacts/gui/.
sitewalk_add_gtest(sitewalk_gui_tests
  SOURCES orbit_camera_test.cpp plain_parts_test.cpp verdict_timeline_test.cpp vtk_view_test.cpp panels_test.cpp
          main_window_test.cpp
  LIBS sitewalk_gui Qt6::Test
  TIMEOUT 180)

# Video import, the laptop camera, the saved map and voxels, export, field use (toolbar at
# 1366x768 in Spanish, contrast, glove sizes, keyboard).
sitewalk_add_gtest(sitewalk_gui_field_tests
  SOURCES media_sources_test.cpp map_layers_test.cpp export_menu_test.cpp field_use_test.cpp
  LIBS sitewalk_gui Qt6::Test opencv_core opencv_imgproc opencv_videoio
  TIMEOUT 120)
