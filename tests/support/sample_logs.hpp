#pragma once
// Simulated sample logs for tests: sample_logs/<name>.yaml simulated once into the build
// tree's cache (keyed by scenario content and simulator version) and reused by every
// test and test run after that.

#include <string>

namespace adit::test {

/// Folder with log.bag, truth_*.tum, world_*.pcd, truth_map.yaml and manifest.json.
std::string sampleLog(const std::string& scenarioName);

}  // namespace adit::test
