#include "engine/sim/roadway_fittings.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

namespace adit::sim {
namespace {

constexpr int kCableSide = -1;  // cables and pipe hang on the right wall
constexpr double kSetProud = 0.13, kSetFlange = 0.12, kSetEmbed = 0.04;
constexpr double kPlateSize = 0.15, kPlateProud = 0.02, kPlateEmbed = 0.03;
constexpr double kStrapWidth = 0.25, kStrapProud = 0.008, kStrapEmbed = 0.04;
constexpr double kCableRadius = 0.025, kCableSag = 0.03, kPipeRadius = 0.15, kPipeHeight = 0.6;

// (a, y, z) -> world: a along the roadway (or across it, for a stub), (y, z) in the section.
using SectionMap = std::function<Eigen::Vector3d(double a, double y, double z)>;

// Eight corners, bit 0 of the index choosing a, bit 1 the segment end, bit 2 the offset.
void addHexahedron(TriangleMesh& mesh, const std::array<Eigen::Vector3d, 8>& c, Material m) {
  std::uint32_t v[8];
  for (int i = 0; i < 8; ++i) v[i] = mesh.addVertex(c[static_cast<std::size_t>(i)].cast<float>());
  mesh.addQuad(v[0], v[2], v[3], v[1], m);
  mesh.addQuad(v[4], v[5], v[7], v[6], m);
  mesh.addQuad(v[0], v[1], v[5], v[4], m);
  mesh.addQuad(v[2], v[6], v[7], v[3], m);
  mesh.addQuad(v[0], v[4], v[6], v[2], m);
  mesh.addQuad(v[1], v[3], v[7], v[5], m);
}

// A block on the section segment p0-p1 between offsets lo..hi along the segment's outward
// normal n (negative: into the roadway), from a0 to a1.
void addBlock(TriangleMesh& mesh, const SectionMap& map, double a0, double a1, const Eigen::Vector2d& p0,
              const Eigen::Vector2d& p1, const Eigen::Vector2d& n, double lo, double hi, Material m) {
  std::array<Eigen::Vector3d, 8> c;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector2d p = ((i & 2) ? p1 : p0) + ((i & 4) ? hi : lo) * n;
    c[static_cast<std::size_t>(i)] = map((i & 1) ? a1 : a0, p.x(), p.y());
  }
  addHexahedron(mesh, c, m);
}

// An 8-sided prism along a centre line of (a, y, z) nodes; rings lie in the section planes.
void addTube(TriangleMesh& mesh, const SectionMap& map, const std::vector<Eigen::Vector3d>& line, double radius,
             Material m) {
  constexpr int kSides = 8;
  std::vector<std::array<std::uint32_t, kSides>> rings;
  for (const auto& n : line) {
    std::array<std::uint32_t, kSides> ring;
    for (int i = 0; i < kSides; ++i) {
      const double phi = 2 * M_PI * i / kSides;
      ring[static_cast<std::size_t>(i)] =
          mesh.addVertex(map(n.x(), n.y() + radius * std::cos(phi), n.z() + radius * std::sin(phi)).cast<float>());
    }
    rings.push_back(ring);
  }
  for (std::size_t r = 0; r + 1 < rings.size(); ++r)
    for (std::size_t i = 0; i < kSides; ++i)
      mesh.addQuad(rings[r][i], rings[r][(i + 1) % kSides], rings[r + 1][(i + 1) % kSides], rings[r + 1][i], m);
  for (std::size_t end : {std::size_t{0}, rings.size() - 1}) {
    const auto& n = line[end];
    const std::uint32_t centre = mesh.addVertex(map(n.x(), n.y(), n.z()).cast<float>());
    for (std::size_t i = 0; i < kSides; ++i) mesh.addTriangle(rings[end][i], rings[end][(i + 1) % kSides], centre, m);
  }
}

class Fitter {
 public:
  Fitter(TriangleMesh& mesh, const RoadwayGeometry& g, const CoalRoadwaySpec& spec)
      : mesh_(mesh), g_(g), sec_(g.section()), spec_(spec), half_(sec_.width() / 2) {}

  void run() {
    const SectionMap roadway = [&](double s, double y, double z) { return g_.roadwayPoint(s, y, z); };
    const double sp = spec_.support_spacing;
    const double first = std::ceil((g_.begin() + 0.4 - sp / 2) / sp) * sp + sp / 2;
    int row = 0;
    for (double s = first; s <= g_.end() - 0.4; s = first + sp * ++row)
      if (!nearJunction(s, half_ + 0.25)) support(roadway, s, row);
    for (const auto& c : g_.crosscuts()) {
      const SectionMap stub = [&](double u, double v, double z) { return g_.stubPoint(c, u, v, z); };
      int k = 0;
      for (double u = half_ + 0.6; u <= half_ + c.length - 0.4; u = half_ + 0.6 + sp * ++k) support(stub, u, k);
    }
    if (spec_.cables || spec_.pipes) services(roadway);
  }

 private:
  bool nearJunction(double s, double margin, int side = 0) const {
    for (const auto& c : g_.crosscuts())
      if ((side == 0 || c.side == side) && std::abs(s - c.chainage) < margin) return true;
    return false;
  }

  // Local rock offset under a section point (so plates sit on the rough surface).
  double rockAt(const SectionMap& map, double a, double y, double z) const { return g_.rockOffset(map(a, y, z)); }

  void support(const SectionMap& map, double a, int row) {
    if (sec_.arched())
      steelSet(map, a);
    else
      boltRow(map, a, row);
  }

  void steelSet(const SectionMap& map, double a) {
    const double a0 = a - kSetFlange / 2, a1 = a + kSetFlange / 2;
    for (int side : {1, -1})
      addBlock(mesh_, map, a0, a1, {side * half_, -0.05}, {side * half_, sec_.wallHeight() + 0.02}, {side, 0.0},
               -kSetProud, kSetEmbed, Material::Steel);
    const auto& lat = sec_.lateral();
    for (std::size_t i = 0; i + 1 < lat.size(); ++i) {
      const Eigen::Vector2d p0(lat[i], sec_.roofAt(lat[i])), p1(lat[i + 1], sec_.roofAt(lat[i + 1]));
      const Eigen::Vector2d d = (p1 - p0).normalized();
      addBlock(mesh_, map, a0, a1, p0 - 0.01 * d, p1 + 0.01 * d, {-d.y(), d.x()}, -kSetProud, kSetEmbed,
               Material::Steel);
    }
  }

  void boltRow(const SectionMap& map, double a, int row) {
    const double h = sec_.height();
    const int count = sec_.width() >= 4.5 ? 5 : 4;
    const double span = half_ - 0.5;
    for (int i = 0; i < count; ++i) {
      const double y = -span + 2 * span * i / (count - 1);
      const double d = rockAt(map, a, y, h);
      addBlock(mesh_, map, a - kPlateSize / 2, a + kPlateSize / 2, {y - kPlateSize / 2, h}, {y + kPlateSize / 2, h},
               {0.0, 1.0}, d - kPlateProud, d + kPlateEmbed, Material::Steel);
    }
    const int strapEvery = std::max(1, static_cast<int>(std::lround(3.0 / spec_.support_spacing)));
    if (row % strapEvery != 0) return;
    const double extent = half_ - 0.3;
    const int pieces = std::max(1, static_cast<int>(std::lround(2 * extent / 0.5)));
    for (int i = 0; i < pieces; ++i) {
      const double y0 = -extent + 2 * extent * i / pieces, y1 = -extent + 2 * extent * (i + 1) / pieces;
      const double d = rockAt(map, a, 0.5 * (y0 + y1), h);
      addBlock(mesh_, map, a - kStrapWidth / 2, a + kStrapWidth / 2, {y0, h}, {y1, h}, {0.0, 1.0}, d - kStrapProud,
               d + kStrapEmbed, Material::Steel);
    }
  }

  // Cables and pipe along the right wall, in runs broken where a cross-cut opens that wall.
  void services(const SectionMap& map) {
    const double standoff = sec_.arched() ? kSetProud : 0.0;
    const double cableY = kCableSide * (half_ - standoff - 0.1);
    const double cableZ = std::min(2.2, sec_.wallHeight() - 0.25);
    const double pipeY = kCableSide * (half_ - standoff - 0.05 - kPipeRadius);
    const double sp = spec_.support_spacing;
    const double hook = sp * std::max(1.0, std::round(1.5 / sp));
    std::vector<std::pair<double, double>> runs;
    double start = g_.begin() + 0.3;
    for (const auto& c : g_.crosscuts())
      if (c.side == kCableSide) {
        runs.emplace_back(start, c.chainage - half_ - 0.1);
        start = c.chainage + half_ + 0.1;
      }
    runs.emplace_back(start, g_.end() - 0.3);
    for (const auto& [r0, r1] : runs) {
      std::vector<double> nodes{r0};
      for (double s = std::ceil(r0 / hook + 1e-6) * hook; s < r1 - 0.2; s += hook) nodes.push_back(s);
      nodes.push_back(r1);
      if (spec_.cables) {
        for (int i = -1; i <= 1; ++i) {
          const double z = cableZ + 0.065 * i;
          std::vector<Eigen::Vector3d> line;
          for (std::size_t k = 0; k < nodes.size(); ++k) {
            if (k > 0) {
              const double span = nodes[k] - nodes[k - 1];
              line.emplace_back(0.5 * (nodes[k] + nodes[k - 1]), cableY, z - kCableSag * std::pow(span / hook, 2));
            }
            line.emplace_back(nodes[k], cableY, z);
          }
          addTube(mesh_, map, line, kCableRadius, Material::Cable);
        }
        for (double s : nodes)  // hooks: bars from the rock over the cables
          addBlock(mesh_, map, s - 0.01, s + 0.01, {kCableSide * (half_ + 0.05), cableZ + 0.11},
                   {cableY - kCableSide * 0.05, cableZ + 0.11}, {0.0, 1.0}, -0.01, 0.01, Material::Steel);
      }
      if (spec_.pipes) {
        std::vector<Eigen::Vector3d> line;
        for (double s : nodes) line.emplace_back(s, pipeY, kPipeHeight);
        addTube(mesh_, map, line, kPipeRadius, Material::Pipe);
        for (std::size_t k = 0; k < nodes.size(); k += 3)  // posts from the floor
          addBlock(mesh_, map, nodes[k] - 0.04, nodes[k] + 0.04, {pipeY, -0.05}, {pipeY, kPipeHeight}, {1.0, 0.0},
                   -0.04, 0.04, Material::Steel);
      }
    }
  }

  TriangleMesh& mesh_;
  const RoadwayGeometry& g_;
  const RoadwaySection& sec_;
  const CoalRoadwaySpec& spec_;
  const double half_;
};

}  // namespace

void addRoadwayFittings(TriangleMesh& mesh, const RoadwayGeometry& geometry, const CoalRoadwaySpec& spec) {
  Fitter(mesh, geometry, spec).run();
}

}  // namespace adit::sim
