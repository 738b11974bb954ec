#include "engine/sim/roadway_rock.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

namespace adit::sim {
namespace {

constexpr double kStationStep = 0.25;  // [m] between roadway rings
constexpr double kStubStep = 0.25;     // [m] between stub rings

using Ring = std::vector<std::uint32_t>;

struct Station {
  double s;
  int junction;  // crosscut index, or -1
  int q;         // index into the section's lateral positions: s = chainage + lateral[q]
};

class RockBuilder {
 public:
  explicit RockBuilder(const RoadwayGeometry& g) : g_(g), sec_(g.section()), m_(sec_.lateralSegments()) {}

  TriangleMesh build() {
    makeStations();
    for (const Station& st : stations_) {
      Ring ring(sec_.size());
      for (std::size_t k = 0; k < sec_.size(); ++k) ring[k] = roadwayVertex(st.s, k);
      rings_.push_back(std::move(ring));
    }
    roadwayTube();
    const Eigen::Vector3d back = -flat(g_.axis().planarTangent(g_.begin()));
    const Eigen::Vector3d front = flat(g_.axis().planarTangent(g_.end()));
    endWall(
        rings_.front(), [&](double y, double z) { return g_.roadwayPoint(g_.begin(), y, z); }, back);
    endWall(
        rings_.back(), [&](double y, double z) { return g_.roadwayPoint(g_.end(), y, z); }, front);
    for (std::size_t j = 0; j < g_.crosscuts().size(); ++j) stub(static_cast<int>(j));
    return std::move(mesh_);
  }

 private:
  static Eigen::Vector3d flat(const Eigen::Vector2d& v) { return {v.x(), v.y(), 0.0}; }

  void makeStations() {
    const double half = sec_.width() / 2;
    const auto n = static_cast<int>(std::ceil((g_.end() - g_.begin()) / kStationStep));
    const double step = (g_.end() - g_.begin()) / n;
    for (int i = 0; i <= n; ++i) {
      const double s = g_.begin() + step * i;
      bool nearJunction = false;
      for (const auto& c : g_.crosscuts()) nearJunction |= std::abs(s - c.chainage) < half + 0.1;
      if (!nearJunction) stations_.push_back({s, -1, -1});
    }
    for (std::size_t j = 0; j < g_.crosscuts().size(); ++j)
      for (int q = 0; q <= m_; ++q)
        stations_.push_back(
            {g_.crosscuts()[j].chainage + sec_.lateral()[static_cast<std::size_t>(q)], static_cast<int>(j), q});
    std::sort(stations_.begin(), stations_.end(), [](const Station& a, const Station& b) { return a.s < b.s; });
    junctionStations_.assign(g_.crosscuts().size(), std::vector<std::size_t>(static_cast<std::size_t>(m_ + 1)));
    for (std::size_t i = 0; i < stations_.size(); ++i)
      if (stations_[i].junction >= 0)
        junctionStations_[static_cast<std::size_t>(stations_[i].junction)][static_cast<std::size_t>(stations_[i].q)] =
            i;
  }

  std::uint32_t roadwayVertex(double s, std::size_t k) {
    const Eigen::Vector2d& p = sec_.point(k);
    Eigen::Vector3d v = g_.roadwayPoint(s, p.x(), p.y());
    if (sec_.rough(k)) v += g_.rockOffset(v) * g_.roadwayNormal(s, sec_.normal(k));
    return mesh_.addVertex(v.cast<float>());
  }

  std::uint32_t stubVertex(const RoadwayCrosscut& c, double u, std::size_t k) {
    const Eigen::Vector2d& p = sec_.point(k);
    Eigen::Vector3d v = g_.stubPoint(c, u, p.x(), p.y());
    if (sec_.rough(k)) v += g_.rockOffset(v) * g_.stubNormal(c, p.x(), sec_.normal(k));
    return mesh_.addVertex(v.cast<float>());
  }

  // A grid cell whose corners (in cyclic order) lie inside or outside a cross-cut's vault;
  // the vault's edges are cell diagonals, so a cell is inside, outside, or cut in two.
  void cell(const std::array<std::uint32_t, 4>& id, const std::array<bool, 4>& inside, bool keepInside, Material m) {
    const int count = inside[0] + inside[1] + inside[2] + inside[3];
    if (count == 4) {
      if (keepInside) mesh_.addQuad(id[0], id[1], id[2], id[3], m);
    } else if (count == 3) {
      std::size_t miss = 0;
      while (inside[miss]) ++miss;
      const auto at = [&](std::size_t o) { return id[(miss + o) % 4]; };
      if (keepInside)
        mesh_.addTriangle(at(1), at(2), at(3), m);
      else
        mesh_.addTriangle(at(3), at(0), at(1), m);
    } else if (!keepInside) {
      mesh_.addQuad(id[0], id[1], id[2], id[3], m);
    }
  }

  // Roof point with lateral index iy of a roadway ring, seen from a cross-cut on `side`:
  // its distance from the axis towards the cross-cut in lateral steps (negative: other side).
  int vaultP(int side, std::size_t k) const {
    const int iy = 2 * m_ + sec_.wallSegments() - static_cast<int>(k % sec_.size());
    return side * (iy - m_ / 2);
  }

  void roadwayTube() {
    const std::size_t n = sec_.size();
    for (std::size_t j = 0; j + 1 < stations_.size(); ++j) {
      const Station &a = stations_[j], &b = stations_[j + 1];
      const bool junction = a.junction >= 0 && a.junction == b.junction;
      const int side = junction ? g_.crosscuts()[static_cast<std::size_t>(a.junction)].side : 0;
      for (std::size_t k = 0; k < n; ++k) {
        const std::array<std::uint32_t, 4> id = {rings_[j][k], rings_[j][(k + 1) % n], rings_[j + 1][(k + 1) % n],
                                                 rings_[j + 1][k]};
        const Material mat = sec_.floorSegment(k) ? Material::Floor : Material::Rock;
        if (junction && sec_.wallSegment(side, k)) continue;  // the opening
        if (junction && sec_.roofSegment(k)) {
          const int p0 = vaultP(side, k), p1 = vaultP(side, k + 1);
          if (p0 >= 0 && p1 >= 0) {
            const int qa = std::abs(a.q - m_ / 2), qb = std::abs(b.q - m_ / 2);
            cell(id, {p0 >= qa, p1 >= qa, p1 >= qb, p0 >= qb}, false, mat);
            continue;
          }
        }
        mesh_.addQuad(id[0], id[1], id[2], id[3], mat);
      }
    }
  }

  void stub(int index) {
    const RoadwayCrosscut& c = g_.crosscuts()[static_cast<std::size_t>(index)];
    const auto& js = junctionStations_[static_cast<std::size_t>(index)];
    const auto& lat = sec_.lateral();
    const int half = m_ / 2, nw = sec_.wallSegments();
    const auto ringAt = [&](int q) -> const Ring& { return rings_[js[static_cast<std::size_t>(q)]]; };

    // The vault over the roadway: grid (P, q) with u = lateral[half + P], v = lateral[q];
    // inside where P >= |q - half|, on the diagonal it is the roadway's own roof vertex.
    std::vector<std::vector<std::uint32_t>> grid(static_cast<std::size_t>(half + 1),
                                                 std::vector<std::uint32_t>(static_cast<std::size_t>(m_ + 1), 0));
    for (int P = 0; P <= half; ++P)
      for (int q = 0; q <= m_; ++q) {
        const int Q = std::abs(q - half);
        auto& id = grid[static_cast<std::size_t>(P)][static_cast<std::size_t>(q)];
        if (P == Q)
          id = ringAt(q)[sec_.roofIndex(half + c.side * P)];
        else if (P > Q)
          id = stubVertex(c, lat[static_cast<std::size_t>(half + P)], sec_.roofIndex(q));
      }
    for (int P = 0; P < half; ++P)
      for (int q = 0; q < m_; ++q) {
        const auto g = [&](int p, int qq) { return grid[static_cast<std::size_t>(p)][static_cast<std::size_t>(qq)]; };
        const auto in = [&](int p, int qq) { return p >= std::abs(qq - half); };
        cell({g(P, q), g(P + 1, q), g(P + 1, q + 1), g(P, q + 1)},
             {in(P, q), in(P + 1, q), in(P + 1, q + 1), in(P, q + 1)}, true, Material::Rock);
      }

    // The stub's first ring, in the roadway's wall plane, is made of the roadway's
    // vertices around the opening and of the vault's outer edge.
    Ring first(sec_.size());
    const std::size_t corner = c.side > 0 ? sec_.floorIndex(m_) : sec_.floorIndex(0);
    for (int q = 0; q <= m_; ++q) first[sec_.floorIndex(q)] = ringAt(q)[corner];
    for (int j = 0; j <= nw; ++j) {
      first[sec_.wallIndex(1, j)] = ringAt(m_)[sec_.wallIndex(c.side, j)];
      first[sec_.wallIndex(-1, j)] = ringAt(0)[sec_.wallIndex(c.side, j)];
    }
    for (int q = 1; q < m_; ++q)
      first[sec_.roofIndex(q)] = grid[static_cast<std::size_t>(half)][static_cast<std::size_t>(q)];

    const double u0 = sec_.width() / 2;
    const auto rings = static_cast<int>(std::ceil(c.length / kStubStep));
    Ring prev = first;
    for (int r = 1; r <= rings; ++r) {
      const double u = u0 + c.length * r / rings;
      Ring ring(sec_.size());
      for (std::size_t k = 0; k < sec_.size(); ++k) ring[k] = stubVertex(c, u, k);
      tube(prev, ring);
      prev = std::move(ring);
    }
    const double uEnd = u0 + c.length;
    endWall(
        prev, [&](double v, double z) { return g_.stubPoint(c, uEnd, v, z); }, c.side * g_.axis().left(c.chainage));
  }

  void tube(const Ring& a, const Ring& b) {
    const std::size_t n = sec_.size();
    for (std::size_t k = 0; k < n; ++k)
      mesh_.addQuad(a[k], a[(k + 1) % n], b[(k + 1) % n], b[k],
                    sec_.floorSegment(k) ? Material::Floor : Material::Rock);
  }

  // Closes a ring with a rough wall: two inner rings shrunk towards the section's centre
  // (displaced along `outward`) and a fan.
  void endWall(const Ring& ring, const std::function<Eigen::Vector3d(double, double)>& at,
               const Eigen::Vector3d& outward) {
    const std::size_t n = sec_.size();
    const Eigen::Vector2d centre(0.0, sec_.height() / 2);
    const auto vertex = [&](const Eigen::Vector2d& p) {
      Eigen::Vector3d v = at(p.x(), p.y());
      v += g_.rockOffset(v) * outward;
      return mesh_.addVertex(v.cast<float>());
    };
    Ring outer = ring;
    for (double t : {2.0 / 3.0, 1.0 / 3.0}) {
      Ring inner(n);
      for (std::size_t k = 0; k < n; ++k) inner[k] = vertex(centre + t * (sec_.point(k) - centre));
      for (std::size_t k = 0; k < n; ++k)
        mesh_.addQuad(outer[k], outer[(k + 1) % n], inner[(k + 1) % n], inner[k], Material::Rock);
      outer = std::move(inner);
    }
    const std::uint32_t mid = vertex(centre);
    for (std::size_t k = 0; k < n; ++k) mesh_.addTriangle(outer[k], outer[(k + 1) % n], mid, Material::Rock);
  }

  const RoadwayGeometry& g_;
  const RoadwaySection& sec_;
  const int m_;
  std::vector<Station> stations_;
  std::vector<std::vector<std::size_t>> junctionStations_;
  std::vector<Ring> rings_;
  TriangleMesh mesh_;
};

}  // namespace

TriangleMesh buildRoadwayRock(const RoadwayGeometry& geometry) { return RockBuilder(geometry).build(); }

}  // namespace adit::sim
