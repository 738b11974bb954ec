#pragma once
// The versions of Adit's engine and of the libraries it was built with, for About boxes
// and bug reports (the GUI adds Qt and VTK).

#include <string>
#include <utility>
#include <vector>

namespace adit::project {

/// {"Adit", "0.1.0"}, {"Eigen", "3.4.0"}, {"PCL", ...}, ... in a fixed order.
std::vector<std::pair<std::string, std::string>> engineVersions();

}  // namespace adit::project
