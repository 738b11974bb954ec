#pragma once
// Parsing the JSON files Adit reads (project.json, reviews, edits, zones, bundle
// manifests): nlohmann's parser refuses bad syntax with json::parse_error but a number out of
// a double's range ("1e999") with json::out_of_range; both become one core::Error here.

#include <nlohmann/json.hpp>
#include <string>

namespace adit::core {

/// The parsed document. Throws core::Error(file, "byte N", "not valid JSON") for bad syntax,
/// core::Error(file, "", "not valid JSON (number overflow parsing '...')") for a number no
/// double holds.
nlohmann::json parseJsonText(const std::string& text, const std::string& file);

}  // namespace adit::core
