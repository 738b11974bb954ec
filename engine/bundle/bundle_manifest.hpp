#pragma once
// Internal to engine/bundle: the manifest's names and its summary.

#include <nlohmann/json.hpp>
#include <string>

#include "engine/bundle/bundle.hpp"

namespace adit::bundle {

inline constexpr const char* kManifestFormat = "adit-bundle";
inline constexpr const char* kManifestName = "manifest.json";
inline constexpr const char* kSignatureName = "manifest.sig";

/// The summary of a manifest (throws core::Error naming `file` and the key for a manifest
/// that lacks what a summary needs).
BundleSummary summaryOf(const nlohmann::json& manifest, const std::string& file);

}  // namespace adit::bundle
