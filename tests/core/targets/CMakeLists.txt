hew_add_gtest(targets_test SOURCES TargetsTest.cpp DEPS hew::targets LABELS unit)
hew_add_gtest(image_file_test SOURCES ImageFileTest.cpp DEPS hew::targets LABELS unit)
