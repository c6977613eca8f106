hew_add_gtest(jobs_test SOURCES CalibrationJobTest.cpp GuidedAcquisitionTest.cpp DEPS hew::jobs hew::study ${OpenCV_LIBS} LABELS "unit;threads")
target_include_directories(jobs_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
