#pragma once
// Ground truth as steps take it: a trajectory file, or a simulator run folder (the output
// of `adit simulate`), which holds truth_<frame>.tum for every body.

#include <string>

namespace adit::io {

/// A file: itself. A folder: its truth_<frame>.tum, or core::Error naming the folder and
/// saying what the truth was wanted for (`purpose`, e.g. "to align the map to").
std::string truthTrajectoryFor(const std::string& fileOrRunFolder, const std::string& frame,
                               const std::string& purpose);

}  // namespace adit::io
