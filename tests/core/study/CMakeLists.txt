hew_add_gtest(study_test SOURCES StudyTest.cpp DEPS hew::study LABELS "unit;threads")
target_include_directories(study_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
# The direction of each chapter 2 claim the README marks reproduced (a few hundred trials).
hew_add_gtest(study_claims_test SOURCES StudyClaimTest.cpp DEPS hew::study LABELS slow)
