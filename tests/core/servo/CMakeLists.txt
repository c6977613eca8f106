hew_add_gtest(servo_test
  SOURCES InteractionMatrixTest.cpp ServoTest.cpp GoalPatternTest.cpp BlobTrackerTest.cpp
          ServoSimulationTest.cpp
  DEPS hew::servo LABELS unit)
hew_add_gtest(servo_study_test SOURCES ServoStudyTest.cpp DEPS hew::servo LABELS slow)
# The servo on acquisition's simulated cell (passed on main after the merge: 1.6 s).
hew_add_gtest(servo_cell_test SOURCES CellServoTest.cpp DEPS hew::servo_cell LABELS unit)
