#pragma once
// The reports of `adit localize`: events.json, localize.json (machines) and localize.md
// (people: the summary, the events, the paper's histograms, the accuracy against truth).

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "engine/amcl/amcl_params.hpp"
#include "engine/amcl/localize_pipeline.hpp"
#include "engine/amcl/localize_stats.hpp"
#include "engine/amcl/localizer.hpp"

namespace adit::amcl {

struct LocalizeReport {
  LocalizeInputs inputs;
  AmclParams params;
  LocalizeSummary summary;
  AccuracyReport accuracy;
  std::vector<Histogram> histograms;
  std::vector<LocalizerEvent> events;
  LocalizerCounts counts;
  core::Stamp log_start;
};

nlohmann::json eventsJson(const LocalizeReport& r);
nlohmann::json localizeJson(const LocalizeReport& r);
std::string localizeMarkdown(const LocalizeReport& r);

}  // namespace adit::amcl
