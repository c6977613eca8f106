hew_add_gtest(sim_test SOURCES SimTest.cpp DEPS hew::sim LABELS e2e)
