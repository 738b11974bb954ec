#include "app/adit/bench_table.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "engine/core/error.hpp"
#include "engine/core/markdown_table.hpp"

namespace adit::cli {
namespace {

// Baselines we measure against, by the prefix of their benchmark names.
constexpr const char* kBaselinePrefixes[] = {"BM_Pcl", "BM_OpenCv", "BM_Nav2"};

bool isBaseline(const std::string& name) {
  return std::any_of(std::begin(kBaselinePrefixes), std::end(kBaselinePrefixes),
                     [&](const char* p) { return name.rfind(p, 0) == 0; });
}

bool isOurs(const std::string& name) { return name.rfind("BM_Adit", 0) == 0; }

/// "Os2_32x1024/0" for BM_AditLio_Os2_32x1024/0/iterations:1: what must match between ours and
/// a baseline. How a benchmark was run (iterations:N, real_time, repeats:N, ...) is not part of it.
std::string caseOf(const std::string& name) {
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const std::size_t slash = name.find('/', start);
    parts.push_back(name.substr(start, slash == std::string::npos ? std::string::npos : slash - start));
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  const std::size_t first = parts[0].find('_', 3);  // after "BM_"
  std::string key = first == std::string::npos ? "" : parts[0].substr(first + 1);
  for (std::size_t i = 1; i < parts.size(); ++i) {
    const std::string& p = parts[i];
    const bool runOption = p == "real_time" || p == "manual_time" || p.rfind("iterations:", 0) == 0 ||
                           p.rfind("repeats:", 0) == 0 || p.rfind("threads:", 0) == 0 || p.rfind("min_time:", 0) == 0;
    if (!runOption) key += "/" + p;
  }
  return key;
}

double toMs(double t, const std::string& unit) {
  if (unit == "ns") return t / 1e6;
  if (unit == "us") return t / 1e3;
  if (unit == "s") return t * 1e3;
  return t;
}

std::string msText(double ms) { return ms >= 100 ? fmt::format("{:.0f} ms", ms) : fmt::format("{:.3g} ms", ms); }

}  // namespace

std::vector<BenchResult> readBenchmarkJson(const nlohmann::json& j, const std::string& program,
                                           const std::string& source) {
  if (!j.is_object() || !j.contains("benchmarks") || !j["benchmarks"].is_array())
    throw core::Error(source, "", "not Google Benchmark JSON (no 'benchmarks' list)");
  std::vector<BenchResult> out;
  for (const auto& b : j["benchmarks"]) {
    if (b.value("run_type", "iteration") != "iteration") continue;
    if (!b.contains("name") || !b.contains("real_time"))
      throw core::Error(source, "benchmarks", "an entry without name or real_time");
    out.push_back({program, b["name"].get<std::string>(),
                   toMs(b["real_time"].get<double>(), b.value("time_unit", "ns")), b.value("iterations", 0L)});
  }
  return out;
}

std::vector<BenchRow> pairWithBaselines(const std::vector<BenchResult>& results) {
  std::vector<BenchRow> rows;
  std::vector<bool> paired(results.size(), false);
  for (const BenchResult& r : results) {
    if (isBaseline(r.name)) continue;
    BenchRow row{r, {}};
    if (isOurs(r.name))
      for (std::size_t i = 0; i < results.size(); ++i) {
        const BenchResult& b = results[i];
        if (b.program == r.program && isBaseline(b.name) && caseOf(b.name) == caseOf(r.name)) {
          row.baselines.push_back(b);
          paired[i] = true;
        }
      }
    rows.push_back(row);
  }
  // A baseline without a counterpart of ours is still shown, on its own row.
  for (std::size_t i = 0; i < results.size(); ++i)
    if (isBaseline(results[i].name) && !paired[i]) rows.push_back({results[i], {}});
  return rows;
}

std::string benchMarkdown(const std::vector<BenchRow>& rows) {
  core::MarkdownTable t({{"program"},
                         {"benchmark"},
                         {"Adit", core::MarkdownTable::Right},
                         {"baseline (same run)"},
                         {"baseline", core::MarkdownTable::Right},
                         {"baseline / Adit", core::MarkdownTable::Right}});
  for (const BenchRow& r : rows) {
    if (r.baselines.empty()) {
      t.row({r.ours.program, r.ours.name, msText(r.ours.ms), "", "", ""});
      continue;
    }
    for (std::size_t i = 0; i < r.baselines.size(); ++i) {
      const BenchResult& b = r.baselines[i];
      t.row({i == 0 ? r.ours.program : "", i == 0 ? r.ours.name : "", i == 0 ? msText(r.ours.ms) : "", b.name,
             msText(b.ms), r.ours.ms > 0 ? fmt::format("{:.1f}x", b.ms / r.ours.ms) : "–"});
    }
  }
  return t.str();
}

nlohmann::json benchJson(const std::vector<BenchRow>& rows) {
  nlohmann::json list = nlohmann::json::array();
  for (const BenchRow& r : rows) {
    nlohmann::json baselines = nlohmann::json::array();
    for (const BenchResult& b : r.baselines)
      baselines.push_back({{"name", b.name}, {"ms", b.ms}, {"ratio", r.ours.ms > 0 ? b.ms / r.ours.ms : 0.0}});
    list.push_back({{"program", r.ours.program},
                    {"name", r.ours.name},
                    {"ms", r.ours.ms},
                    {"iterations", r.ours.iterations},
                    {"baselines", baselines}});
  }
  return {{"benchmarks", list}};
}

}  // namespace adit::cli
