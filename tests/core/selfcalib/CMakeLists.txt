hew_add_gtest(selfcalib_test
  SOURCES UniquenessTest.cpp SelfCalibrationTest.cpp VispRealDataTest.cpp
  DEPS hew::selfcalib hew::targets nlohmann_json::nlohmann_json LABELS unit)
