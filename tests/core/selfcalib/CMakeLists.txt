hew_add_gtest(selfcalib_test
  SOURCES UniquenessTest.cpp SelfCalibrationTest.cpp TracksTest.cpp VispRealDataTest.cpp
  DEPS hew::selfcalib hew::targets nlohmann_json::nlohmann_json LABELS unit)
hew_add_gtest(selfcalib_study_test
  SOURCES SelfCalibStudyTest.cpp
  DEPS hew::selfcalib LABELS slow TIMEOUT 300)
