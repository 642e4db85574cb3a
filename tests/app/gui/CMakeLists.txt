# The console's widget and screenshot tests (need an X display for VTK: run under xvfb-run).
# Screenshots land in ${SITEWALK_BINARY_DIR}/artifacts/gui/.
sitewalk_add_gtest(sitewalk_gui_tests
  SOURCES orbit_camera_test.cpp plain_parts_test.cpp verdict_timeline_test.cpp vtk_view_test.cpp panels_test.cpp
          main_window_test.cpp
  LIBS sitewalk_gui Qt6::Test
  TIMEOUT 180)
