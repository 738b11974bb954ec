// adit bench pairs each of our benchmarks with the baselines of the same case in the same run.
#include "app/adit/bench_table.hpp"

#include <gtest/gtest.h>

#include "engine/core/error.hpp"

namespace adit::cli {
namespace {

nlohmann::json run(std::initializer_list<std::pair<const char*, double>> timesMs) {
  nlohmann::json j = {{"context", {{"num_cpus", 2}}}, {"benchmarks", nlohmann::json::array()}};
  for (const auto& [name, ms] : timesMs)
    j["benchmarks"].push_back({{"name", name},
                               {"run_type", "iteration"},
                               {"real_time", ms * 1e6},
                               {"cpu_time", ms * 1e6},
                               {"time_unit", "ns"},
                               {"iterations", 3}});
  j["benchmarks"].push_back({{"name", "BM_AditLio_Os2_mean"}, {"run_type", "aggregate"}, {"real_time", 1.0}});
  return j;
}

TEST(BenchTable, OursArePairedWithTheBaselinesOfTheSameCaseAndTheRatioIsBaselineOverOurs) {
  const auto results = readBenchmarkJson(run({{"BM_AditLio_Os2", 10},
                                              {"BM_PclGicp_Os2", 250},
                                              {"BM_AditLio_Livox", 5},
                                              {"BM_PclGicp_Livox", 100},
                                              {"BM_AditTwoStep/0", 2},
                                              {"BM_PclIcpThenNdt/0/iterations:8", 300},
                                              {"BM_PclIcpThenNdt/1/iterations:8", 900},
                                              {"BM_PclGicp_Rosette", 40},
                                              {"BM_MapIndexBuild/1", 26}}),
                                         "adit_bench_x", "x.json");
  ASSERT_EQ(results.size(), 9u) << "aggregates are left out";
  const auto rows = pairWithBaselines(results);
  // Paired baselines are not rows of their own; the two without a counterpart are.
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows[4].ours.name, "BM_PclIcpThenNdt/1/iterations:8");
  EXPECT_EQ(rows[5].ours.name, "BM_PclGicp_Rosette");
  EXPECT_EQ(rows[0].ours.name, "BM_AditLio_Os2");
  ASSERT_EQ(rows[0].baselines.size(), 1u);
  EXPECT_EQ(rows[0].baselines[0].name, "BM_PclGicp_Os2");
  EXPECT_DOUBLE_EQ(rows[0].baselines[0].ms, 250);
  ASSERT_EQ(rows[2].baselines.size(), 1u);
  EXPECT_EQ(rows[2].baselines[0].name, "BM_PclIcpThenNdt/0/iterations:8") << "the same arguments only";
  EXPECT_TRUE(rows[3].baselines.empty());
  const std::string md = benchMarkdown(rows);
  EXPECT_NE(md.find("| BM_PclGicp_Os2 | 250 ms | 25.0x |"), std::string::npos) << md;
  EXPECT_NE(md.find("| BM_PclIcpThenNdt/0/iterations:8 | 300 ms | 150.0x |"), std::string::npos) << md;
  const nlohmann::json j = benchJson(rows);
  EXPECT_DOUBLE_EQ(j["benchmarks"][1]["baselines"][0]["ratio"].get<double>(), 20.0);
}

TEST(BenchTable, OutputThatIsNotBenchmarkJsonIsNamed) {
  EXPECT_THROW(readBenchmarkJson(nlohmann::json::object(), "p", "out.json"), core::Error);
}

}  // namespace
}  // namespace adit::cli
