hew_add_gtest(selfcalib_test
  SOURCES UniquenessTest.cpp SelfCalibrationTest.cpp TracksTest.cpp VispRealDataTest.cpp
  DEPS hew::selfcalib hew::targets nlohmann_json::nlohmann_json LABELS unit)
hew_add_gtest(selfcalib_study_test
  SOURCES SelfCalibStudyTest.cpp
  DEPS hew::selfcalib LABELS slow TIMEOUT 300)
# The inputs shared by `selfcalibrate` and the GUI page (library hew_selfcalib_session).
if(TARGET hew_selfcalib_session)
  hew_add_gtest(selfcalib_session_test SOURCES SelfCalibInputTest.cpp
                DEPS hew::selfcalib_session LABELS unit)
endif()
