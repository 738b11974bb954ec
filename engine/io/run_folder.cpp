#include "engine/io/run_folder.hpp"

#include <filesystem>

#include "engine/core/error.hpp"

namespace adit::io {

std::string truthTrajectoryFor(const std::string& path, const std::string& frame, const std::string& purpose) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(path, ec)) return path;
  const std::string f = (fs::path(path) / ("truth_" + frame + ".tum")).string();
  if (!fs::exists(f, ec)) throw core::Error(path, "", "has no truth_" + frame + ".tum " + purpose);
  return f;
}

}  // namespace adit::io
