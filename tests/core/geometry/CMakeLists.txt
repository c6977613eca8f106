hew_add_gtest(geometry_test SOURCES RotationTest.cpp TransformTest.cpp DEPS hew::geometry LABELS unit)
