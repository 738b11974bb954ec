#include "engine/project/versions.hpp"

#include <embree3/rtcore_config.h>
#include <pcl/pcl_config.h>
#include <tbb/version.h>
#include <Eigen/Core>
#include <boost/version.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/core/version.hpp>

#include "adit_version.hpp"
#include "engine/sim/simulator.hpp"

namespace adit::project {
namespace {
std::string dotted(int a, int b, int c) {
  return std::to_string(a) + "." + std::to_string(b) + "." + std::to_string(c);
}
}  // namespace

std::vector<std::pair<std::string, std::string>> engineVersions() {
  return {
      {"Adit", ADIT_VERSION_STRING},
      {"Adit simulator", sim::kSimulatorVersion},
      {"Eigen", dotted(EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION)},
      {"PCL", PCL_VERSION_PRETTY},
      {"OpenCV", CV_VERSION},
      {"Embree", RTC_VERSION_STRING},
      {"oneTBB", dotted(TBB_VERSION_MAJOR, TBB_VERSION_MINOR, TBB_VERSION_PATCH)},
      {"Boost", dotted(BOOST_VERSION / 100000, BOOST_VERSION / 100 % 1000, BOOST_VERSION % 100)},
      {"nlohmann/json", dotted(NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH)},
  };
}

}  // namespace adit::project
