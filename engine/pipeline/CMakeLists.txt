# engine/pipeline: recipes (the commissioning day as YAML) run into a project through the
# step registry, unchanged tasks skipped by content hash (adit pipeline).
adit_library(adit_pipeline
  SOURCES pipeline_run.cpp recipe.cpp
  DEPS adit_core adit_project
  PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp)
