# The findings editor (review), compiled into sitewalk_gui.
target_sources(sitewalk_gui PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/review_panel.cpp ${CMAKE_CURRENT_SOURCE_DIR}/review_panel.hpp
  ${CMAKE_CURRENT_SOURCE_DIR}/finding_editor.cpp ${CMAKE_CURRENT_SOURCE_DIR}/finding_editor.hpp
  ${CMAKE_CURRENT_SOURCE_DIR}/export_runner.cpp ${CMAKE_CURRENT_SOURCE_DIR}/export_runner.hpp
  ${CMAKE_CURRENT_SOURCE_DIR}/export_menu.cpp ${CMAKE_CURRENT_SOURCE_DIR}/export_menu.hpp
  ${CMAKE_CURRENT_SOURCE_DIR}/foxglove_record_action.cpp ${CMAKE_CURRENT_SOURCE_DIR}/foxglove_record_action.hpp)
