hew_add_gtest(servo_test
  SOURCES InteractionMatrixTest.cpp ServoTest.cpp GoalPatternTest.cpp BlobTrackerTest.cpp
  DEPS hew::servo LABELS unit)
hew_add_gtest(servo_study_test SOURCES ServoStudyTest.cpp DEPS hew::servo LABELS slow)
# CellServoTest.cpp (the servo on acquisition's simulated cell) is not registered yet: it
# compiles but was not run before the deadline of issue 14. Register it once it has passed:
# hew_add_gtest(servo_cell_test SOURCES CellServoTest.cpp DEPS hew::servo_cell LABELS unit)
