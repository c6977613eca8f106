hew_add_gtest(targets_test SOURCES TargetsTest.cpp DEPS hew::targets LABELS unit)
