#include "engine/sim/simulation_cache.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <fmt/format.h>

#include <filesystem>

#include "engine/core/error.hpp"
#include "engine/sim/simulator.hpp"

namespace adit::sim {
namespace fs = std::filesystem;

std::string cacheKey(const Scenario& s) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a
  const auto feed = [&](const std::string& text) {
    for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
    h = (h ^ 0xFF) * 1099511628211ULL;
  };
  feed(s.text);
  feed(std::to_string(s.seed));  // `adit simulate --seed` overrides the text's seed
  feed(kSimulatorVersion);
  return s.name + "-" + fmt::format("{:016x}", h);
}

std::string cachedSimulation(const Scenario& s, const std::string& cacheDir, core::Progress& progress) {
  fs::create_directories(cacheDir);
  const std::string dir = (fs::path(cacheDir) / cacheKey(s)).string();
  const std::string lockPath = dir + ".lock";
  const int fd = ::open(lockPath.c_str(), O_CREAT | O_RDWR, 0644);
  if (fd < 0) throw core::Error(lockPath, "", "cannot create the cache lock file");
  ::flock(fd, LOCK_EX);  // released when fd closes, also if this process dies
  try {
    if (!fs::exists(fs::path(dir) / "manifest.json")) {
      std::error_code ec;
      fs::remove_all(dir, ec);  // an interrupted earlier run
      simulate(s, dir, progress);
    }
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
  return dir;
}

}  // namespace adit::sim
