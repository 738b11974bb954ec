#pragma once
// Trajectory files: TUM ("timestamp tx ty tz qx qy qz qw" per line, the format evo and the
// TUM RGB-D tools read) and KITTI odometry (12 numbers per line, the row-major 3x4 [R|t];
// stamps in an optional separate times file, one seconds value per line). Readers reject
// bad input with a core::Error naming the file and the line; writers are atomic and keep
// full precision (stamps exact to the nanosecond, poses in shortest round-trip form).

#include <string>

#include "engine/core/trajectory.hpp"

namespace adit::io {

enum class TrajectoryFormat { Tum, Kitti };

/// By extension: ".tum" -> Tum, ".kitti" -> Kitti. ".txt" -> Tum, except an existing .txt file
/// whose first data line has 12 numbers (KITTI's own poses/NN.txt) -> Kitti. Any other
/// extension: sniff the first data line of the file (8 numbers -> Tum, 12 -> Kitti); throws
/// core::Error if it cannot tell.
TrajectoryFormat trajectoryFormatOf(const std::string& path);

/// TUM: '#' comments and blank lines skipped. Errors name the line: wrong column count,
/// non-numeric, non-finite, quaternion whose norm is more than 1e-3 from 1 (smaller
/// deviations are normalised), timestamps not strictly increasing.
core::Trajectory readTum(const std::string& path);
/// Stamps via core::formatSeconds (exact to the ns), poses in shortest round-trip form;
/// a '#' header line naming the columns comes first.
void writeTum(const std::string& path, const core::Trajectory& t);

/// KITTI: stamps are i * period_s unless `timesPath` is given (one seconds value per line, as
/// KITTI's times.txt; must be strictly increasing). Errors: not 12 numbers, rotation not
/// orthonormal or not right-handed (> 1e-3; smaller deviations are re-orthonormalised),
/// times / poses count mismatch, period not positive.
core::Trajectory readKitti(const std::string& path, const std::string& timesPath = "", double period_s = 0.1);
/// Writes the poses; if timesPath is not empty also writes the stamps (seconds) there.
void writeKitti(const std::string& path, const core::Trajectory& t, const std::string& timesPath = "");

/// readTum or readKitti (default period, no times file) by trajectoryFormatOf.
core::Trajectory readTrajectory(const std::string& path);
void writeTrajectory(const std::string& path, const core::Trajectory& t, TrajectoryFormat f);

}  // namespace adit::io
