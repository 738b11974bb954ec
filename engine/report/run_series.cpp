#include "engine/report/run_series.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"

namespace adit::report {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string c;
  while (std::getline(in, c, ',')) cells.push_back(c);
  return cells;
}

std::size_t columnIndex(const std::vector<std::string>& header, const std::string& name, const std::string& path) {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw core::Error(path, "line 1", "no column '" + name + "'");
  return static_cast<std::size_t>(it - header.begin());
}

}  // namespace

double csvNumber(const std::string& cell) {
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  return end == cell.c_str() ? NAN : v;
}

void forEachCsvRow(const std::string& path, const std::vector<std::string>& names,
                   const std::function<void(const std::vector<std::string>&)>& row) {
  std::istringstream in(core::readFile(path));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  std::vector<std::size_t> index;
  for (const std::string& n : names) index.push_back(columnIndex(header, n, path));
  std::vector<std::string> named(names.size());
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    for (std::size_t c = 0; c < index.size(); ++c) named[c] = index[c] < cells.size() ? cells[index[c]] : "";
    row(named);
  }
}

std::vector<std::vector<double>> readCsvColumns(const std::string& path, const std::vector<std::string>& names) {
  std::vector<std::vector<double>> cols(names.size());
  forEachCsvRow(path, names, [&](const std::vector<std::string>& cells) {
    for (std::size_t c = 0; c < cells.size(); ++c) cols[c].push_back(csvNumber(cells[c]));
  });
  return cols;
}

LocalizationSeries readLocalizationSeries(const std::string& folder) {
  LocalizationSeries s;
  const auto c = readCsvColumns(folder + "/covariance.csv", {"time", "std_x", "std_y", "std_yaw_deg", "agreement"});
  if (c[0].empty()) return s;
  const double t0 = c[0].front();
  for (std::size_t i = 0; i < c[0].size(); ++i) {
    s.t.push_back(c[0][i] - t0);
    s.position_std_m.push_back(std::hypot(c[1][i], c[2][i]));
    s.heading_std_deg.push_back(c[3][i]);
    s.agreement.push_back(c[4][i]);
  }
  s.events = readLocalizationEvents(folder, t0);
  return s;
}

std::vector<LocalizationSeries::Event> readLocalizationEvents(const std::string& folder, double firstScan) {
  std::vector<LocalizationSeries::Event> out;
  const std::string events = folder + "/events.json";
  std::error_code ec;
  if (!std::filesystem::exists(events, ec)) return out;
  try {
    const nlohmann::json j = nlohmann::json::parse(core::readFile(events));
    for (const nlohmann::json& e : j.at("events")) {
      // The stamp is kept as text (all its digits).
      const nlohmann::json& time = e.at("time");
      const double t = time.is_string() ? std::stod(time.get<std::string>()) : time.get<double>();
      out.push_back({t - firstScan, e.at("kind").get<std::string>(), e.value("reason", std::string())});
    }
  } catch (const std::exception& e) {
    throw core::Error(events, "events", std::string("could not be read: ") + e.what());
  }
  return out;
}

}  // namespace adit::report
