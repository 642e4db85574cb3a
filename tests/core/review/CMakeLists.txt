sitewalk_add_gtest(sitewalk_core_review_tests
  SOURCES review_fixture.cpp text_codec_test.cpp review_session_test.cpp regeneration_test.cpp
          autosave_crash_test.cpp json_roundtrip_test.cpp html_escape_test.cpp pdf_writer_test.cpp
          pdf_report_test.cpp hostile_export_test.cpp hostile_import_test.cpp hazard_box_test.cpp
          bcf_checker.cpp bcf_export_test.cpp floor_grid_test.cpp report_text_test.cpp
          mcap_export_test.cpp map_export_test.cpp site_standing_test.cpp
  LIBS sitewalk_core_review sitewalk_core_slam opencv_core opencv_imgcodecs Qt6::Core PkgConfig::MINIZIP
       sitewalk::pcl_io sitewalk::pcl_common
  TIMEOUT 120)
