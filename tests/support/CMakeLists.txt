# Helpers shared by the test programs: temporary folders and small fixtures.
adit_library(adit_test_support SOURCES temp_dir.cpp DEPS adit_core)
