hew_add_gtest(handeye_test SOURCES HandEyeSolversTest.cpp ProjectionHandEyeTest.cpp RobotWorldTest.cpp
  DegeneracyTest.cpp
  MaximumLikelihoodTest.cpp
  DEPS hew::handeye LABELS unit)
# Issue 12's accuracy claims against OpenCV on the synthetic protocol (links OpenCV).
hew_add_gtest(handeye_claims_test SOURCES AccuracyClaimTest.cpp
  DEPS hew::handeye hew::study ${OpenCV_LIBS} LABELS unit)
target_include_directories(handeye_claims_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
# Review D3: 10,000 noisy one-axis, nearly-parallel and small-angle sets (label slow).
hew_add_gtest(handeye_degeneracy_study_test SOURCES DegeneracyStudyTest.cpp
  DEPS hew::handeye LABELS slow TIMEOUT 600)
