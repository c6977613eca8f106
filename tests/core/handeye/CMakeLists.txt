hew_add_gtest(handeye_test SOURCES HandEyeSolversTest.cpp ProjectionHandEyeTest.cpp RobotWorldTest.cpp
  MaximumLikelihoodTest.cpp
  DEPS hew::handeye LABELS unit)
# Issue 12's accuracy claims against OpenCV on the synthetic protocol (links OpenCV).
hew_add_gtest(handeye_claims_test SOURCES AccuracyClaimTest.cpp
  DEPS hew::handeye ${OpenCV_LIBS} LABELS unit)
target_include_directories(handeye_claims_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
