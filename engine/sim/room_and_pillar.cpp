#include "engine/sim/room_and_pillar.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "engine/core/angles.hpp"
#include "engine/core/error.hpp"
#include "engine/sim/noise.hpp"

namespace adit::sim {
namespace {

double smoothstep01(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

}  // namespace

RoomAndPillarWorld::RoomAndPillarWorld(const RoomAndPillarSpec& spec, std::uint64_t seed, int blastsApplied,
                                       const std::string& source)
    : spec_(spec), seed_(seed), blasts_applied_(blastsApplied) {
  layOut(source);
  buildMesh();
}

void RoomAndPillarWorld::layOut(const std::string& source) {
  const RoomAndPillarSpec& s = spec_;
  const double w = s.room_width;
  if (s.ceiling_min > s.ceiling_max)
    throw core::Error(source, "key 'world.room_and_pillar.ceiling_min'", "ceiling_min is above ceiling_max");
  // Pillar columns fit between a west and an east drift, rows between the main tunnel and a north drift.
  const int nx = static_cast<int>(std::floor((s.zone_x - 2 * w - s.pillar_x) / (s.pillar_x + w))) + 1;
  const int ny = static_cast<int>(std::floor((s.zone_y - w - s.main_tunnel_width - s.pillar_y) / (s.pillar_y + w))) + 1;
  if (s.zone_x < 2 * w + s.pillar_x || nx < 1)
    throw core::Error(source, "key 'world.room_and_pillar.pillar_x'",
                      "a pillar of " + std::to_string(s.pillar_x) + " m with rooms of " + std::to_string(w) +
                          " m on both sides does not fit in a zone " + std::to_string(s.zone_x) + " m wide");
  if (s.zone_y < w + s.main_tunnel_width + s.pillar_y || ny < 1)
    throw core::Error(source, "key 'world.room_and_pillar.pillar_y'",
                      "a pillar of " + std::to_string(s.pillar_y) +
                          " m plus the main tunnel and a room does not fit in "
                          "a zone " +
                          std::to_string(s.zone_y) + " m deep");
  const double x0 = w + 0.5 * (s.zone_x - 2 * w - s.pillar_x - (nx - 1) * (s.pillar_x + w));
  const double y0 =
      s.main_tunnel_width + 0.5 * (s.zone_y - w - s.main_tunnel_width - s.pillar_y - (ny - 1) * (s.pillar_y + w));

  std::vector<double> colLo, colHi, rowLo, rowHi;  // pillar extents per column / row
  for (int i = 0; i < nx; ++i) {
    colLo.push_back(x0 + i * (s.pillar_x + w));
    colHi.push_back(colLo.back() + s.pillar_x);
  }
  for (int j = 0; j < ny; ++j) {
    rowLo.push_back(y0 + j * (s.pillar_y + w));
    rowHi.push_back(rowLo.back() + s.pillar_y);
  }
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      pillars_.emplace_back(Eigen::Vector2d(colLo[i], rowLo[j]), Eigen::Vector2d(colHi[i], rowHi[j]));
  open_rects_.emplace_back(Eigen::Vector2d(0, 0), Eigen::Vector2d(s.zone_x, s.zone_y));

  // Headings: the gaps between pillar columns open north; the gaps between rows open east and west.
  for (int k = 0; k <= nx; ++k) {
    const double lo = k == 0 ? 0.0 : colHi[k - 1], hi = k == nx ? s.zone_x : colLo[k];
    headings_.push_back({"N" + std::to_string(k + 1), {0.5 * (lo + hi), s.zone_y}, {0, 1}, hi - lo});
  }
  for (int k = 0; k <= ny; ++k) {
    const double lo = k == 0 ? 0.0 : rowHi[k - 1], hi = k == ny ? s.zone_y : rowLo[k];
    headings_.push_back({"E" + std::to_string(k), {s.zone_x, 0.5 * (lo + hi)}, {1, 0}, hi - lo});
    headings_.push_back({"W" + std::to_string(k), {0, 0.5 * (lo + hi)}, {-1, 0}, hi - lo});
  }

  if (blasts_applied_ < 0 || blasts_applied_ > static_cast<int>(s.blasts.size()))
    throw core::Error(source, "",
                      "world state " + std::to_string(blasts_applied_) + " does not exist (the scenario has " +
                          std::to_string(s.blasts.size()) + " blasts)");
  auto find = [&](const std::string& name, const std::string& key) -> Heading& {
    for (auto& h : headings_)
      if (h.name == name) return h;
    std::string known;
    for (const auto& h : headings_) known += (known.empty() ? "" : ", ") + h.name;
    throw core::Error(source, "key '" + key + "'", "unknown heading '" + name + "' (headings: " + known + ")");
  };
  for (std::size_t b = 0; b < s.blasts.size(); ++b) {
    Heading& h = find(s.blasts[b].heading, "world.room_and_pillar.blasts[" + std::to_string(b) + "].heading");
    if (static_cast<int>(b) >= blasts_applied_) continue;  // validated, not applied in this state
    const Eigen::Vector2d side(-h.direction.y(), h.direction.x());
    const Eigen::Vector2d a = h.face_centre - 0.5 * h.width * side;
    const Eigen::Vector2d c = h.face_centre + 0.5 * h.width * side + s.blasts[b].advance * h.direction;
    open_rects_.emplace_back(a.cwiseMin(c), a.cwiseMax(c));
    h.face_centre += s.blasts[b].advance * h.direction;
  }
  for (std::size_t p = 0; p < s.muck_piles.size(); ++p) {
    const auto& m = s.muck_piles[p];
    const Heading& h = find(m.heading, "world.room_and_pillar.muck_piles[" + std::to_string(p) + "].heading");
    piles_.push_back({h.face_centre - 0.6 * m.radius * h.direction, m.height, m.radius});
  }

  const Eigen::AlignedBox2d box = extent();
  const Eigen::Vector2d margin(2.0, 2.0);
  plan_ = PlanGrid(box.min() - margin, box.sizes() + 2 * margin, s.wall_spacing);
  for (const auto& r : open_rects_) plan_.setRect(r.min(), r.max(), true);
  for (const auto& p : pillars_) plan_.setRect(p.min(), p.max(), false);
  plan_.computeDistances();

  if (s.dump_point.size() != 2)
    throw core::Error(source, "key 'world.room_and_pillar.dump_point'",
                      "expected [x, y], got " + std::to_string(s.dump_point.size()) + " numbers");
  if (!isFree(s.dump_point[0], s.dump_point[1], 1.0))
    throw core::Error(source, "key 'world.room_and_pillar.dump_point'",
                      "the dump point is not in open ground (1 m clearance)");
}

Eigen::AlignedBox2d RoomAndPillarWorld::extent() const {
  Eigen::AlignedBox2d box;
  for (const auto& r : open_rects_) box.extend(r);
  return box;
}

const Heading* RoomAndPillarWorld::heading(const std::string& name) const {
  for (const auto& h : headings_)
    if (h.name == name) return &h;
  return nullptr;
}

double RoomAndPillarWorld::baseFloorHeight(double x, double y) const {
  const RoomAndPillarSpec& s = spec_;
  const double ramp = 0.65 * smoothstep01((x - 0.2 * s.zone_x) / (0.6 * s.zone_x)) +
                      0.35 * smoothstep01((y - 0.15 * s.zone_y) / (0.7 * s.zone_y));
  const double undulation = 0.15 * valueNoise2(x / 20.0, y / 20.0, seed_ + 11);
  const double roughness = 0.02 * valueNoise2(x / 0.7, y / 0.7, seed_ + 12);
  return s.elevation_change * ramp + undulation + roughness;
}

double RoomAndPillarWorld::floorHeight(double x, double y) const {
  double z = baseFloorHeight(x, y);
  for (const auto& p : piles_) {
    const double r2 = (Eigen::Vector2d(x, y) - p.centre).squaredNorm() / (p.radius * p.radius);
    if (r2 < 1.0) z += p.height * (1.0 - r2) * (1.0 - r2);
  }
  return z;
}

double RoomAndPillarWorld::ceilingHeight(double x, double y) const {
  const RoomAndPillarSpec& s = spec_;
  const double t = 0.5 + 0.5 * valueNoise2(x / 18.0, y / 18.0, seed_ + 21);
  return baseFloorHeight(x, y) + s.ceiling_min + (s.ceiling_max - s.ceiling_min) * t +
         0.04 * valueNoise2(x / 0.8, y / 0.8, seed_ + 22);
}

bool RoomAndPillarWorld::isVisibleSurface(const Eigen::Vector3f& p, const Eigen::Vector3f& normal) const {
  const double x = p.x(), y = p.y();
  if (std::abs(normal.z()) > 0.7) return plan_.openAt(x, y);  // floor or ceiling
  return p.z() >= floorHeight(x, y) - 0.1 && p.z() <= ceilingHeight(x, y) + 0.1;
}

bool RoomAndPillarWorld::isFree(double x, double y, double clearance) const {
  return plan_.openAt(x, y) && plan_.clearanceAt(x, y) >= clearance;
}

void RoomAndPillarWorld::buildMesh() {
  buildFloorAndCeiling();
  buildWalls();
}

void RoomAndPillarWorld::buildFloorAndCeiling() {
  // Height fields over the whole plan (under pillars and beyond the zone they are
  // enclosed by walls and never seen). Cells far from open ground are left out.
  const double step = 0.5;
  const Eigen::Vector2d lo = plan_.origin();
  const int nx = static_cast<int>(std::ceil(plan_.width() * plan_.resolution() / step));
  const int ny = static_cast<int>(std::ceil(plan_.height() * plan_.resolution() / step));
  for (int layer = 0; layer < 2; ++layer) {
    const bool floor = layer == 0;
    std::vector<std::uint32_t> ids(static_cast<std::size_t>(nx + 1) * (ny + 1));
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const double x = lo.x() + i * step, y = lo.y() + j * step;
        const double z = floor ? floorHeight(x, y) : ceilingHeight(x, y);
        ids[static_cast<std::size_t>(j) * (nx + 1) + i] =
            mesh_.addVertex(Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)));
      }
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double cx = lo.x() + (i + 0.5) * step, cy = lo.y() + (j + 0.5) * step;
        bool nearOpen = false;
        for (int dy = -1; dy <= 1 && !nearOpen; ++dy)
          for (int dx = -1; dx <= 1 && !nearOpen; ++dx) nearOpen = plan_.openAt(cx + dx * step * 2, cy + dy * step * 2);
        if (!nearOpen) continue;
        const auto at = [&](int a, int b) { return ids[static_cast<std::size_t>(j + b) * (nx + 1) + (i + a)]; };
        mesh_.addQuad(at(0, 0), at(1, 0), at(1, 1), at(0, 1), floor ? Material::Floor : Material::Rock);
      }
  }
  // Muck piles get their own material where they rise above the floor.
  for (std::size_t t = 0; t < mesh_.triangles.size(); ++t) {
    const Eigen::Vector3f c = (mesh_.vertices[mesh_.triangles[t][0]] + mesh_.vertices[mesh_.triangles[t][1]] +
                               mesh_.vertices[mesh_.triangles[t][2]]) /
                              3.0f;
    if (mesh_.materials[t] == Material::Floor && floorHeight(c.x(), c.y()) - baseFloorHeight(c.x(), c.y()) > 0.05)
      mesh_.materials[t] = Material::Muck;
  }
}

void RoomAndPillarWorld::buildWalls() {
  // Walls stand on the open/rock boundaries of the plan grid. Every grid corner on a
  // boundary carries one column of vertices from below the floor to above the ceiling,
  // shared by the wall pieces that meet there, so that the walls are watertight. A
  // column leans by the local tilt and is displaced by roughness along its mitred normal.
  const double tanMax = std::tan(spec_.wall_tilt_max_deg * core::kRadPerDeg);
  const int levels = static_cast<int>(std::ceil((spec_.ceiling_max + 1.2) / 0.5));
  struct Column {
    std::vector<Eigen::Vector2d> normals;
    std::uint32_t first = 0;  // vertex index of level 0
  };
  std::map<std::pair<int, int>, Column> columns;
  struct Edge {
    std::pair<int, int> a, b;
  };
  std::vector<Edge> edges;
  const auto addEdge = [&](std::pair<int, int> a, std::pair<int, int> b, Eigen::Vector2d n) {
    edges.push_back({a, b});
    for (const auto& c : {a, b}) columns[c].normals.push_back(n);
  };
  for (int iy = 0; iy < plan_.height(); ++iy)
    for (int ix = 0; ix < plan_.width(); ++ix) {
      if (!plan_.open(ix, iy)) continue;
      if (!plan_.open(ix + 1, iy)) addEdge({ix + 1, iy}, {ix + 1, iy + 1}, {1, 0});
      if (!plan_.open(ix - 1, iy)) addEdge({ix, iy + 1}, {ix, iy}, {-1, 0});
      if (!plan_.open(ix, iy + 1)) addEdge({ix + 1, iy + 1}, {ix, iy + 1}, {0, 1});
      if (!plan_.open(ix, iy - 1)) addEdge({ix, iy}, {ix + 1, iy}, {0, -1});
    }
  for (auto& [key, col] : columns) {
    const Eigen::Vector2d p = plan_.corner(key.first, key.second);
    // Mitred offset direction: for two walls meeting at a corner, moving the corner by
    // (n1 + n2) / (1 + n1.n2) moves each wall by one unit along its own normal.
    Eigen::Vector2d m = Eigen::Vector2d::Zero();
    if (col.normals.size() == 2) {
      const double d = 1.0 + col.normals[0].dot(col.normals[1]);
      if (d > 1e-6) m = (col.normals[0] + col.normals[1]) / d;
    } else if (col.normals.size() == 1) {
      m = col.normals[0];
    }  // four walls at one corner (rock touching diagonally): leave it unmoved
    const double tilt = tanMax * valueNoise2(p.x() / 15.0, p.y() / 15.0, seed_ + 31);
    const double base = baseFloorHeight(p.x(), p.y());
    const double zb = base - 0.5, zt = ceilingHeight(p.x(), p.y()) + 0.5;
    col.first = static_cast<std::uint32_t>(mesh_.vertices.size());
    for (int k = 0; k <= levels; ++k) {
      const double z = zb + (zt - zb) * k / levels;
      const double rough = spec_.wall_roughness * (valueNoise3(p.x() / 0.5, p.y() / 0.5, z / 0.5, seed_ + 32) +
                                                   0.4 * valueNoise3(p.x() / 0.15, p.y() / 0.15, z / 0.15, seed_ + 33));
      const double offset = tilt * (z - base) + rough;
      const Eigen::Vector2d q = p + m * offset;
      mesh_.addVertex(Eigen::Vector3f(static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(z)));
    }
  }
  for (const auto& e : edges) {
    const std::uint32_t a = columns[e.a].first, b = columns[e.b].first;
    for (int k = 0; k < levels; ++k) mesh_.addQuad(a + k, b + k, b + k + 1, a + k + 1, Material::Rock);
  }
}

}  // namespace adit::sim
