#include "engine/correct/map_index.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <ostream>
#include <string_view>
#include <type_traits>
#include <unordered_map>

#include "engine/core/error.hpp"

namespace adit::correct {

MapIndex::MapIndex(const core::PointCloud& map, const RegistrationParams& p, const std::string& source,
                   std::size_t droppedNonFinite) {
  const auto t0 = std::chrono::steady_clock::now();
  stats_.non_finite = droppedNonFinite;
  if (map.empty() && droppedNonFinite > 0)
    throw core::Error(source, "",
                      "the global map has no finite point: all " + std::to_string(droppedNonFinite) +
                          " points have a NaN or Inf coordinate");
  if (map.empty()) throw core::Error(source, "", "the global map has no points");
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(map.size());
  for (const auto& q : map.points) {
    if (!q.allFinite()) {
      ++stats_.non_finite;
      continue;
    }
    pts.push_back(q.cast<double>());
  }
  if (pts.empty()) throw core::Error(source, "", "the global map has no finite point (all NaN or Inf)");
  stats_.points = pts.size();
  stats_.min = stats_.max = pts.front();
  std::unordered_map<lio::VoxelKey, FloorColumn, lio::VoxelKeyHash> columns;
  for (const auto& q : pts) {
    stats_.min = stats_.min.cwiseMin(q), stats_.max = stats_.max.cwiseMax(q);
    lio::VoxelKey k = lio::voxelKeyOf(q, 1.0 / kColumnSize);
    k.z = 0;
    const auto [it, fresh] = columns.try_emplace(k);
    if (fresh || q.z() < it->second.floor_z) it->second.floor_z = q.z();
    it->second.centre = Eigen::Vector2d(k.x + 0.5, k.y + 0.5) * kColumnSize;
  }
  columns_.reserve(columns.size());
  for (const auto& [k, c] : columns) columns_.push_back(c);
  // A fixed order (the hash map's is not), so the start search is reproducible.
  std::sort(columns_.begin(), columns_.end(), [](const FloorColumn& a, const FloorColumn& b) {
    return a.centre.x() != b.centre.x() ? a.centre.x() < b.centre.x() : a.centre.y() < b.centre.y();
  });
  makePlaneMaps(p);
  coarse_->insert(pts);
  fine_->insert(pts);
  stats_.coarse_cells = coarse_->size(), stats_.fine_cells = fine_->size();
  const lio::PlaneMap::Census fine = fine_->census();
  stats_.fine_planes = fine.planes;
  if (fine.sparse > fine_->size() / 2) {
    stats_.warning = fmt::format(
        "the map is too sparse for {:.2f} m cells: {} of {} cells hold fewer than {} points (a plane needs "
        "them; {:.1f} points per cell on average); use larger fine.voxel",
        p.fine.voxel, fine.sparse, fine_->size(), lio::PlaneMap::kMinPoints,
        static_cast<double>(pts.size()) / static_cast<double>(fine_->size()));
  }
  if (p.fine.planes == "knn") {
    std::vector<Eigen::Vector3f> survey;
    survey.reserve(pts.size());
    for (const auto& q : pts) survey.push_back(q.cast<float>());
    survey_ = std::make_unique<SurveyPoints>(std::move(survey), p.fine.plane_radius);
    // A survey of 15 points/m^2 has about 4 points within 0.3 m of each other: its knn planes
    // would come from the few dense patches, and place a scan worse than the cells.
    const std::size_t step = std::max<std::size_t>(1, pts.size() / 4000);
    std::size_t sampled = 0, planar = 0;
    lio::VoxelPlane plane;
    for (std::size_t i = 0; i < pts.size(); i += step, ++sampled)
      planar += survey_->planeNear(pts[i], p.fine.plane_neighbours, p.fine.plane_thickness, plane);
    stats_.knn_share = static_cast<double>(planar) / static_cast<double>(sampled);
    if (stats_.knn_share < kMinKnnShare) {
      survey_.reset();
      stats_.fine_planes_note = fmt::format(
          "the fine step uses the cells' planes: only {:.0f} % of the survey's points have a plane through their {} "
          "nearest within {:.2f} m (knn planes need {:.0f} %; the survey is too sparse for them)",
          100 * stats_.knn_share, p.fine.plane_neighbours, p.fine.plane_radius, 100 * kMinKnnShare);
    }
  }
  stats_.survey_points = survey_ ? survey_->size() : 0;
  stats_.memory_bytes = coarse_->memoryBytes() + fine_->memoryBytes() + columns_.capacity() * sizeof(FloorColumn) +
                        (survey_ ? survey_->memoryBytes() : 0);
  stats_.build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

namespace {

template <class T>
void put(std::ostream& out, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.write(reinterpret_cast<const char*>(&v), sizeof v);
}

// Bounds-checked reading of what put() wrote.
class Reader {
 public:
  Reader(std::string_view bytes, const std::string& source) : bytes_(bytes), source_(source) {}
  template <class T>
  T get(const char* what) {
    T v;
    need(sizeof v, what);
    std::memcpy(&v, bytes_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  /// A count of records of `recordBytes` each that must fit in what is left.
  std::size_t count(std::size_t recordBytes, const char* what) {
    const auto n = get<std::uint64_t>(what);
    if (recordBytes > 0 && n > (bytes_.size() - at_) / recordBytes) fail(what);
    return static_cast<std::size_t>(n);
  }
  /// n raw bytes into out.
  void copyTo(void* out, std::size_t n, const char* what) {
    need(n, what);
    std::memcpy(out, bytes_.data() + at_, n);
    at_ += n;
  }
  std::string text(const char* what) {
    const std::size_t n = count(1, what);
    std::string t(bytes_.substr(at_, n));
    at_ += n;
    return t;
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  void need(std::size_t n, const char* what) {
    if (bytes_.size() - at_ < n) fail(what);
  }
  [[noreturn]] void fail(const char* what) {
    throw core::Error(source_, std::string("byte ") + std::to_string(at_),
                      std::string("the map index ends inside ") + what);
  }
  std::string_view bytes_;
  const std::string& source_;
  std::size_t at_ = 0;
};

constexpr std::size_t kCellBytes = 4 * sizeof(std::int32_t) + 12 * sizeof(double);

void putPlanes(std::ostream& out, const lio::PlaneMap& planes) {
  const auto cells = planes.moments();
  put(out, static_cast<std::uint64_t>(cells.size()));
  for (const auto& c : cells) {
    put(out, c.key.x), put(out, c.key.y), put(out, c.key.z), put(out, static_cast<std::int32_t>(c.n));
    for (int i = 0; i < 3; ++i) put(out, c.sum[i]);
    for (int i = 0; i < 9; ++i) put(out, c.outer.data()[i]);
  }
}

void getPlanes(Reader& in, lio::PlaneMap& planes, const char* what) {
  const std::size_t n = in.count(kCellBytes, what);
  for (std::size_t k = 0; k < n; ++k) {
    lio::PlaneMap::CellMoments c;
    c.key.x = in.get<std::int32_t>(what), c.key.y = in.get<std::int32_t>(what), c.key.z = in.get<std::int32_t>(what);
    c.n = in.get<std::int32_t>(what);
    for (int i = 0; i < 3; ++i) c.sum[i] = in.get<double>(what);
    for (int i = 0; i < 9; ++i) c.outer.data()[i] = in.get<double>(what);
    planes.restore(c);
  }
}

}  // namespace

void MapIndex::write(std::ostream& out) const {
  const MapIndexStats& s = stats_;
  for (std::size_t v :
       {s.points, s.non_finite, s.coarse_cells, s.fine_cells, s.fine_planes, s.survey_points, s.memory_bytes})
    put(out, static_cast<std::uint64_t>(v));
  for (int i = 0; i < 3; ++i) put(out, s.min[i]), put(out, s.max[i]);
  for (const std::string* t : {&s.warning, &s.fine_planes_note}) {
    put(out, static_cast<std::uint64_t>(t->size()));
    out.write(t->data(), static_cast<std::streamsize>(t->size()));
  }
  put(out, s.knn_share);
  put(out, static_cast<std::uint64_t>(columns_.size()));
  for (const auto& c : columns_) put(out, c.centre.x()), put(out, c.centre.y()), put(out, c.floor_z);
  putPlanes(out, *coarse_);
  putPlanes(out, *fine_);
  put(out, static_cast<std::uint64_t>(survey_ ? survey_->size() : 0));
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float));
  if (survey_)
    out.write(reinterpret_cast<const char*>(survey_->points().data()),
              static_cast<std::streamsize>(survey_->size() * sizeof(Eigen::Vector3f)));
}

MapIndex MapIndex::read(std::string_view bytes, const RegistrationParams& p, const std::string& source) {
  const auto t0 = std::chrono::steady_clock::now();
  Reader in(bytes, source);
  MapIndex m;
  MapIndexStats& s = m.stats_;
  for (std::size_t* v :
       {&s.points, &s.non_finite, &s.coarse_cells, &s.fine_cells, &s.fine_planes, &s.survey_points, &s.memory_bytes})
    *v = static_cast<std::size_t>(in.get<std::uint64_t>("the header"));
  for (int i = 0; i < 3; ++i) s.min[i] = in.get<double>("the extent"), s.max[i] = in.get<double>("the extent");
  s.warning = in.text("the warning");
  s.fine_planes_note = in.text("the fine planes' note");
  s.knn_share = in.get<double>("the knn share");
  m.columns_.resize(in.count(3 * sizeof(double), "the floor columns"));
  for (auto& c : m.columns_) {
    c.centre.x() = in.get<double>("the floor columns"), c.centre.y() = in.get<double>("the floor columns");
    c.floor_z = in.get<double>("the floor columns");
  }
  m.makePlaneMaps(p);
  getPlanes(in, *m.coarse_, "the coarse cells");
  getPlanes(in, *m.fine_, "the fine cells");
  const std::size_t surveyPoints = in.count(3 * sizeof(float), "the survey points");
  if (surveyPoints != s.survey_points || (surveyPoints > 0 && p.fine.planes != "knn"))
    throw core::Error(source, "", "the map index's survey points do not match its header or the fine planes");
  if (surveyPoints > 0) {
    std::vector<Eigen::Vector3f> survey(surveyPoints);
    in.copyTo(survey.data(), surveyPoints * sizeof(Eigen::Vector3f), "the survey points");
    m.survey_ = std::make_unique<SurveyPoints>(std::move(survey), p.fine.plane_radius);
  }
  if (!in.done()) throw core::Error(source, "", "the map index has bytes after its end");
  if (m.coarse_->size() != s.coarse_cells || m.fine_->size() != s.fine_cells)
    throw core::Error(source, "", "the map index's cell counts do not match its header");
  s.build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return m;
}

void MapIndex::makePlaneMaps(const RegistrationParams& p) {
  // Every point counts (no cap): the map is built once and its planes should settle.
  const int all = std::numeric_limits<int>::max();
  coarse_ = std::make_unique<lio::PlaneMap>(p.coarse.voxel, all, p.coarse.max_thickness);
  fine_ = std::make_unique<lio::PlaneMap>(p.fine.voxel, all, p.fine.max_thickness);
}

bool MapIndex::covers(const Eigen::Vector3d& p, double margin) const {
  return (p.array() >= stats_.min.array() - margin).all() && (p.array() <= stats_.max.array() + margin).all();
}

}  // namespace adit::correct
