# engine/correct: prior-map correction (the drone paper's Algorithm 1): the global map's
# plane index at two resolutions and the degeneracy-aware two-step registration.
adit_library(adit_correct
  SOURCES map_index.cpp registration.cpp
  DEPS adit_core adit_lio)
