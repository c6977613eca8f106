hew_add_gtest(selfcalib_test
  SOURCES UniquenessTest.cpp SelfCalibrationTest.cpp
  DEPS hew::selfcalib LABELS unit)
