#pragma once
// Simulated logs cached by content: a scenario's results live in
// <cacheDir>/<name>-<key>, where the key hashes the scenario's text, its effective seed
// (which `adit simulate --seed` may override) and the simulator version, so a changed
// scenario or simulator never reuses stale logs. Safe to call from several processes at
// once (ctest runs tests in parallel): one simulates, the others wait on a file lock and
// reuse its result.

#include <string>

#include "engine/core/progress.hpp"
#include "engine/sim/scenario.hpp"

namespace adit::sim {

/// The folder name the scenario's results get in a cache.
std::string cacheKey(const Scenario& s);

/// Returns the folder holding the scenario's results, simulating them first if needed.
std::string cachedSimulation(const Scenario& s, const std::string& cacheDir, core::Progress& progress);

}  // namespace adit::sim
