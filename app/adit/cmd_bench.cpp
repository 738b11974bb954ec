// `adit bench [--dir DIR] [--only NAME ...] [--filter REGEX] [--json]`: runs the Google
// Benchmark programs of every module (tests/bench/, built into the build tree, not installed)
// and prints one table: our time, each baseline's time in the same run, the ratio
// (bench_table.hpp). docs/benchmarks.md holds the latest table and the machine it ran on.
#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <ostream>
#include <thread>

#include "app/adit/bench_table.hpp"
#include "app/adit/commands.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/temp_folder.hpp"
#include "engine/core/utc_time.hpp"

namespace adit::cli {
namespace fs = std::filesystem;

namespace {

/// tests/bench of the build tree this adit was built in.
std::string defaultBenchDir() {
  if (const char* d = std::getenv("ADIT_BENCH_DIR"); d && *d) return d;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return (exe.parent_path().parent_path() / "tests" / "bench").string();
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

std::string shellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

void addBenchCommand(CLI::App& app, Streams io) {
  auto* cmd = app.add_subcommand(
      "bench", "Run every module's benchmark programs: our times beside the baselines' (same run) and the ratio");
  struct Args {
    std::string dir, filter;
    std::vector<std::string> only;
    bool json = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--dir", a->dir, "Folder of the adit_bench_* programs (default: the build tree's tests/bench)");
  cmd->add_option("--only", a->only, "Only these programs (lio, correct, ... or adit_bench_lio); repeatable");
  cmd->add_option("--filter", a->filter, "Only benchmarks matching this regular expression (--benchmark_filter)");
  cmd->add_flag("--json", a->json, "Print JSON instead of the Markdown table");
  cmd->callback([a, io] {
    const std::string dir = a->dir.empty() ? defaultBenchDir() : a->dir;
    std::vector<std::string> programs;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("adit_bench_", 0) != 0 || !e.is_regular_file() || access(e.path().c_str(), X_OK) != 0) continue;
      const std::string module = name.substr(11);
      if (!a->only.empty() && std::find(a->only.begin(), a->only.end(), module) == a->only.end() &&
          std::find(a->only.begin(), a->only.end(), name) == a->only.end())
        continue;
      programs.push_back(e.path().string());
    }
    std::sort(programs.begin(), programs.end());
    if (programs.empty())
      throw core::Error(dir, "",
                        a->only.empty()
                            ? "holds no adit_bench_* programs (they are built in the build tree, tests/bench)"
                            : "holds none of the programs asked for");
    const core::TempFolder tmp;
    std::vector<BenchResult> results;
    nlohmann::json context;
    for (const std::string& program : programs) {
      const std::string name = fs::path(program).filename().string();
      const std::string out = tmp.file(name + ".json"), log = tmp.file(name + ".log");
      io.err << "running " << name << " ... " << std::flush;
      const auto t0 = std::chrono::steady_clock::now();
      std::string command =
          shellQuoted(program) + " --benchmark_out=" + shellQuoted(out) + " --benchmark_out_format=json";
      if (!a->filter.empty()) command += " --benchmark_filter=" + shellQuoted(a->filter);
      command += " > " + shellQuoted(log) + " 2>&1";
      const int rc = std::system(command.c_str());
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (rc != 0) {
        io.err << "failed (exit " << rc << ")\n" << core::readFile(log);
        throw core::Error(program, "", "the benchmark program failed; its output is above");
      }
      io.err << fmt::format("{:.0f} s\n", s);
      const nlohmann::json j = nlohmann::json::parse(core::readFile(out));
      if (context.is_null() && j.contains("context")) context = j["context"];
      const auto r = readBenchmarkJson(j, name, out);
      results.insert(results.end(), r.begin(), r.end());
    }
    const std::vector<BenchRow> rows = pairWithBaselines(results);
    const std::string machine =
        fmt::format("{}, {} cores, {}", cpuModel(), std::thread::hardware_concurrency(), core::utcNow());
    if (a->json) {
      nlohmann::json j = benchJson(rows);
      j["machine"] = {{"cpu", cpuModel()},
                      {"cores", std::thread::hardware_concurrency()},
                      {"date", core::utcNow()},
                      {"benchmark_context", context}};
      io.out << j.dump(2) << "\n";
    } else {
      io.out << "Machine: " << machine << "\n\n" << benchMarkdown(rows);
    }
  });
}

}  // namespace adit::cli
