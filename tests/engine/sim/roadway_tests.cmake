# roadway tests
adit_gtest(adit_sim_roadway_tests sim DEPS adit_sim
  SOURCES engine/sim/coal_roadway_test.cpp engine/sim/drone_flight_test.cpp)
