hew_add_gtest(pose_test
  SOURCES PoseTestData.cpp OrthogonalRotationTest.cpp PointPoseTest.cpp CoplanarPoseTest.cpp
          LinePoseTest.cpp NonlinearPoseTest.cpp DegenerateInputTest.cpp
          RealChessboardPoseTest.cpp PoseOptionsTest.cpp PoseStudyTest.cpp
  DEPS hew::pose LABELS unit)
# The section 4.10 study at 300 rotations / 40 azimuths: the direction of every chapter-4 claim
# its summary marks reproduced (a few seconds in Release; label slow).
hew_add_gtest(pose_study_claims_test SOURCES PoseStudyClaimsTest.cpp
  DEPS hew::pose LABELS slow)
