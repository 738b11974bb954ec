#pragma once
// Where the odometry's first scan lies in the global map: the T_GM that starts Algorithm 1.
// Three ways: a given pose (refined by registration), a marker the vehicle starts at (a
// search over headings and the floor around it), or an automatic search along the whole map:
// candidate poses on a grid of floor columns x headings x heights are scored by the share of
// a scan sample that lands on coarse map planes, the best are refined by the two-step
// registration, and the winner must beat every other place by a margin. A repetitive
// roadway can make the start ambiguous: then the search says so instead of guessing.

#include <string>
#include <vector>

#include "engine/core/stamp.hpp"
#include "engine/correct/correct_params.hpp"
#include "engine/correct/registration.hpp"

namespace adit::correct {

struct InitialGuess {
  enum class Kind { Search, Pose, Marker };
  Kind kind = Kind::Search;
  /// Pose: x y z [m] and yaw [rad] of the body in the map; roll and pitch come from the odometry.
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0;
  std::string marker;  ///< Marker: its id (position holds its coordinates)
};

struct InitialAlignment {
  core::Pose3 pose = core::Pose3::Identity();  ///< map <- body at the first scan
  std::string method;                          ///< "pose", "marker M200", "search"
  std::size_t candidates = 0;                  ///< scored by the search
  double score = 0;                            ///< share of the scan on map planes at the result
  double runner_up = 0;                        ///< the best other place's score (search)
  Eigen::Vector3d runner_up_position = Eigen::Vector3d::Zero();
  RegistrationResult registration;  ///< the refinement of the result
  double seconds = 0;
  core::Stamp at;  ///< the scan time when the start was found (the search waits for a submap)
};

/// A start candidate after its refinement by registration.
struct RefinedStart {
  core::Pose3 pose = core::Pose3::Identity();
  RegistrationResult r;
};
/// Whether `slid`, a refinement that cannot place the scan along a translation (the axis of a
/// plain roadway), lies along that direction from `placed`: then it slid there from its
/// candidate and stopped anywhere, and is `placed`'s roadway rather than another place.
bool slidAlong(const RefinedStart& slid, const RefinedStart& placed, double distinct);
/// Best first: accepted refinements (a wrong place usually leaves residuals above the
/// acceptance limit), then by the share of the scan matched; except that a placed refinement
/// within search.min_margin of a first one slid along it ranks first (its share says nothing
/// about where along the roadway the start is).
void rankRefinedStarts(std::vector<RefinedStart>& refined, const SearchParams& s);

/// `scan`: the first scan, or the odometry's map of the first metres (deskewed, in the first
/// scan's body frame); `T_lio`: odometry world <- body then (its
/// roll and pitch are gravity's). Throws core::Error naming mapName when the start cannot be
/// found: a pose or marker off the map (outside its extent: a map in another frame or unit),
/// a scan that matches nothing there, or an ambiguous search.
InitialAlignment alignInitial(const MapIndex& map, const std::vector<Eigen::Vector3d>& scan, const core::Pose3& T_lio,
                              const InitialGuess& guess, const CorrectParams& params, const std::string& mapName);

}  // namespace adit::correct
