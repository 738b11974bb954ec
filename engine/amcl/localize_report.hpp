#pragma once
// The reports of `adit localize`: events.json, localize.json (machines) and localize.md
// (people: the summary, the events, the paper's histograms, the accuracy against truth).

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "engine/amcl/localize_pipeline.hpp"

namespace adit::amcl {

nlohmann::json eventsJson(const LocalizeResult& r);
nlohmann::json localizeJson(const LocalizeResult& r);
std::string localizeMarkdown(const LocalizeResult& r);

}  // namespace adit::amcl
