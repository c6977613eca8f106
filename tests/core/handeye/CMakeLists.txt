hew_add_gtest(handeye_test SOURCES HandEyeSolversTest.cpp ProjectionHandEyeTest.cpp RobotWorldTest.cpp
  DEPS hew::handeye LABELS unit)
