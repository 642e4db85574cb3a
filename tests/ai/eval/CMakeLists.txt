sitewalk_add_gtest(sitewalk_ai_eval_tests
  SOURCES confusion_matrix_test.cpp labels_csv_test.cpp inspection_eval_test.cpp hazard_eval_test.cpp
  LIBS sitewalk_ai_eval SQLite::SQLite3
  TIMEOUT 120)
