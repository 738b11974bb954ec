# coal roadway world and drone flight (owned by the roadway work)
target_sources(adit_sim PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/coal_roadway.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/drone_flight.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/roadway_axis.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/roadway_fittings.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/roadway_geometry.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/roadway_rock.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/roadway_section.cpp)
