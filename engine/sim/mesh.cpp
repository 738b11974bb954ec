#include "engine/sim/mesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>

#include "engine/sim/noise.hpp"

namespace adit::sim {

std::uint32_t TriangleMesh::addVertex(const Eigen::Vector3f& v) {
  vertices.push_back(v);
  return static_cast<std::uint32_t>(vertices.size() - 1);
}

void TriangleMesh::addTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, Material m) {
  triangles.emplace_back(static_cast<int>(a), static_cast<int>(b), static_cast<int>(c));
  materials.push_back(m);
}

void TriangleMesh::addQuad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d, Material m) {
  addTriangle(a, b, c, m);
  addTriangle(a, c, d, m);
}

void TriangleMesh::append(const TriangleMesh& other) {
  const int offset = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) triangles.push_back(t + Eigen::Vector3i::Constant(offset));
  materials.insert(materials.end(), other.materials.begin(), other.materials.end());
}

namespace {
double triangleArea(const TriangleMesh& m, std::size_t i) {
  const auto& t = m.triangles[i];
  const Eigen::Vector3d a = m.vertices[t[0]].cast<double>(), b = m.vertices[t[1]].cast<double>(),
                        c = m.vertices[t[2]].cast<double>();
  return 0.5 * (b - a).cross(c - a).norm();
}
}  // namespace

double TriangleMesh::area() const {
  double s = 0;
  for (std::size_t i = 0; i < triangles.size(); ++i) s += triangleArea(*this, i);
  return s;
}

void addBox(TriangleMesh& mesh, const Eigen::Vector3f& center, const Eigen::Vector3f& size, float yaw, Material m) {
  const Eigen::Matrix3f R = Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  std::uint32_t v[8];
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3f corner((i & 1 ? 0.5f : -0.5f) * size.x(), (i & 2 ? 0.5f : -0.5f) * size.y(),
                                 (i & 4 ? 0.5f : -0.5f) * size.z());
    v[i] = mesh.addVertex(center + R * corner);
  }
  mesh.addQuad(v[0], v[2], v[3], v[1], m);  // bottom
  mesh.addQuad(v[4], v[5], v[7], v[6], m);  // top
  mesh.addQuad(v[0], v[1], v[5], v[4], m);  // -y
  mesh.addQuad(v[2], v[6], v[7], v[3], m);  // +y
  mesh.addQuad(v[0], v[4], v[6], v[2], m);  // -x
  mesh.addQuad(v[1], v[3], v[7], v[5], m);  // +x
}

SurfaceSample sampleSurface(const TriangleMesh& mesh, double density, std::uint64_t seed) {
  SurfaceSample out;
  Rng rng(seed);
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    // Expected count area*density, realised by stochastic rounding to stay unbiased.
    const double expected = triangleArea(mesh, i) * density;
    auto n = static_cast<std::size_t>(expected);
    if (rng.uniform() < expected - static_cast<double>(n)) ++n;
    const auto& t = mesh.triangles[i];
    const Eigen::Vector3f &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const Eigen::Vector3f normal = (b - a).cross(c - a).normalized();
    for (std::size_t k = 0; k < n; ++k) {
      double u = rng.uniform(), w = rng.uniform();
      if (u + w > 1) {
        u = 1 - u;
        w = 1 - w;
      }
      out.points.push_back(a + static_cast<float>(u) * (b - a) + static_cast<float>(w) * (c - a));
      out.materials.push_back(mesh.materials[i]);
      out.normals.push_back(normal);
    }
  }
  return out;
}

}  // namespace adit::sim
