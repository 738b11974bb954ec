#pragma once
// Triangle meshes of simulated mine worlds. Each triangle carries a material id, so
// that a ray hit can tell rock from a steel set or a cable (for intensities).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace adit::sim {

enum class Material : std::uint8_t { Rock = 0, Floor = 1, Steel = 2, Cable = 3, Pipe = 4, Muck = 5 };

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;   ///< [m], world frame
  std::vector<Eigen::Vector3i> triangles;  ///< indices into vertices, counter-clockwise
  std::vector<Material> materials;         ///< one per triangle

  std::uint32_t addVertex(const Eigen::Vector3f& v);
  void addTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, Material m);
  /// Quad a-b-c-d (in order around its edge) as two triangles.
  void addQuad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d, Material m);
  void append(const TriangleMesh& other);
  std::size_t size() const { return triangles.size(); }
  /// Total surface area [m^2].
  double area() const;
};

/// A closed box (12 triangles) between corners lo and hi, optionally rotated about z.
void addBox(TriangleMesh& mesh, const Eigen::Vector3f& center, const Eigen::Vector3f& size, float yaw, Material m);

/// Samples points uniformly on the surface with the given density [points / m^2],
/// deterministic for a seed. Returns positions and, per point, the triangle's material.
struct SurfaceSample {
  std::vector<Eigen::Vector3f> points;
  std::vector<Material> materials;
  std::vector<Eigen::Vector3f> normals;  ///< unit normal of the triangle each point lies on
};
SurfaceSample sampleSurface(const TriangleMesh& mesh, double pointsPerSquareMetre, std::uint64_t seed);

}  // namespace adit::sim
