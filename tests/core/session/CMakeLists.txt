hew_add_gtest(session_test SOURCES SessionTest.cpp DEPS hew::session LABELS unit)
hew_add_gtest(sample_target_pose_test SOURCES SampleTargetPoseTest.cpp DEPS hew::session LABELS unit)
hew_add_gtest(robot_pose_format_test SOURCES RobotPoseFormatTest.cpp DEPS hew::session LABELS unit)
