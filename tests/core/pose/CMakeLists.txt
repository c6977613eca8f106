hew_add_gtest(pose_test
  SOURCES PoseTestData.cpp OrthogonalRotationTest.cpp PointPoseTest.cpp CoplanarPoseTest.cpp
          LinePoseTest.cpp NonlinearPoseTest.cpp DegenerateInputTest.cpp
          RealChessboardPoseTest.cpp
  DEPS hew::pose LABELS unit)
