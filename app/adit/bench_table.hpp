#pragma once
// `adit bench`'s table: the results of Google Benchmark programs (their JSON output) with
// each of our benchmarks beside the baselines measured in the same run. Pairing is by name,
// within one program: BM_Adit<Thing>[_<case>][/<args>] is ours, BM_Pcl<Method>[_<case>][/<args>]
// (or another baseline prefix) with the same case and arguments is its baseline, e.g.
// BM_AditLio_Os2_32x1024 and BM_PclGicp_Os2_32x1024, BM_AditTwoStep/0 and BM_PclIcpThenNdt/0.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace adit::cli {

struct BenchResult {
  std::string program;  ///< "adit_bench_lio"
  std::string name;     ///< "BM_AditLio_Os2_32x1024"
  double ms = 0;        ///< real time per iteration
  long iterations = 0;
};

struct BenchRow {
  BenchResult ours;
  std::vector<BenchResult> baselines;  ///< each with ratio baseline.ms / ours.ms
};

/// The runs of one program's --benchmark_out JSON (aggregates left out). Throws core::Error
/// naming `source` when it is not benchmark JSON.
std::vector<BenchResult> readBenchmarkJson(const nlohmann::json& j, const std::string& program,
                                           const std::string& source);

/// Every result that is not a baseline, with its baselines.
std::vector<BenchRow> pairWithBaselines(const std::vector<BenchResult>& results);

/// A Markdown table (program, benchmark, time, baseline, its time, ratio).
std::string benchMarkdown(const std::vector<BenchRow>& rows);

/// The same as JSON: {benchmarks: [{program, name, ms, iterations, baselines: [{name, ms, ratio}]}]}.
nlohmann::json benchJson(const std::vector<BenchRow>& rows);

}  // namespace adit::cli
