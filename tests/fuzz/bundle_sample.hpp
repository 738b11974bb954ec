#pragma once
// The bundle the bundle targets and their seeds share: a fixed Ed25519 key (from a constant
// seed, so the harness trusts what the seed writer signed) and a small exported bundle whose
// files (map, masks, targets, AMCL parameters) are the same on every run.

#include <string>
#include <vector>

#include "engine/bundle/archive.hpp"
#include "engine/bundle/keys.hpp"

namespace adit::fuzz {

/// The same key pair on every call and in every process.
bundle::KeyPair sampleKey();
/// Exports the sample bundle (a 40 x 20 roadway map with a keepout and a speed zone and a
/// target, a forced export) to `file`.
void exportSampleBundle(const std::string& file);
/// The sample bundle's members other than manifest.json and manifest.sig (made once).
const std::vector<bundle::Member>& sampleFiles();
/// manifest.json signed with sampleKey() (manifest.sig), then sampleFiles().
std::vector<bundle::Member> signedWith(const std::string& manifest);

}  // namespace adit::fuzz
