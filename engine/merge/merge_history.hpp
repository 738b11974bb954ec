#pragma once
// The history actions of a plain merge folder (`adit merge --out DIR --list | --restore V |
// --remap MAP.yaml`): each adds a version (never rewinds) and publishes the current map.

#include <string>

#include "engine/merge/versions.hpp"

namespace adit::merge {

/// One line per version, oldest first, the current one marked.
std::string versionListText(const VersionStore& store);
/// A new version that is a copy of version `id`. Throws core::Error naming the folder when
/// it has no versions or no such version.
VersionInfo restoreVersion(VersionStore& store, const std::string& id);
/// A new version from a full remap (a fresh chain: no parent; it records the version it
/// replaces).
VersionInfo remapVersion(VersionStore& store, const std::string& mapPath);

}  // namespace adit::merge
