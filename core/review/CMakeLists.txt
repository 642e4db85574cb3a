# sitewalk_core_review: the review model over the inspection store, and the exporters.
add_library(sitewalk_core_review STATIC
  text_codec.cpp helvetica_metrics.cpp jpeg_info.cpp pdf_writer.cpp pdf_layout.cpp
  inspection_snapshot.cpp hazard_box.cpp map_plan.cpp report_text.cpp floor_grid.cpp floor_plan.cpp report_parts.cpp
  json_pose.cpp record_json.cpp json_export.cpp json_import.cpp
  html_report.cpp markdown_report.cpp csv_checklist.cpp pdf_report.cpp exporter.cpp
  review_commands.cpp review_session.cpp regeneration.cpp
  name_uuid.cpp xml_writer.cpp zip_writer.cpp bcf_export.cpp
  mcap_writer.cpp foxglove_schemas.cpp foxglove_messages.cpp mcap_export.cpp mcap_recording.cpp map_export.cpp map_colours.cpp
  site_standing.cpp)
target_link_libraries(sitewalk_core_review PUBLIC sitewalk_core_store sitewalk_core_types
                      nlohmann_json::nlohmann_json)
# The map exports read and write map files through core/slam (PCL's I/O, the LAS writer).
target_link_libraries(sitewalk_core_review PRIVATE sitewalk_core_slam)
# The BCF export decodes, draws on and encodes its snapshots (OpenCV) and deflates its archive
# (zlib, whose CRC-32 the MCAP writer uses too); nothing in the headers shows them, so they stay private.
target_link_libraries(sitewalk_core_review PRIVATE opencv_core opencv_imgproc opencv_imgcodecs ZLIB::ZLIB)
target_include_directories(sitewalk_core_review PRIVATE ${OpenCV_INCLUDE_DIRS})
sitewalk_target_options(sitewalk_core_review)
