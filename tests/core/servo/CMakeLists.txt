hew_add_gtest(servo_test
  SOURCES InteractionMatrixTest.cpp ServoTest.cpp GoalPatternTest.cpp BlobTrackerTest.cpp
  DEPS hew::servo LABELS unit)
hew_add_gtest(servo_study_test SOURCES ServoStudyTest.cpp DEPS hew::servo LABELS slow)
if(TARGET hew_servo_cell)
  hew_add_gtest(servo_cell_test SOURCES CellServoTest.cpp DEPS hew::servo_cell LABELS unit)
endif()
