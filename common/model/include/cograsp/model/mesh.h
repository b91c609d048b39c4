#pragma once
/// @file Triangle meshes: loading (assimp), closedness checks, mass properties and
/// closest-point queries with an axis-aligned bounding-box tree.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace cograsp {

/// An indexed triangle mesh. Vertices are columns of @p vertices; each column of
/// @p triangles holds three vertex indices, counter-clockwise seen from outside.
struct TriangleMesh {
  Eigen::Matrix3Xd vertices;  ///< 3 x V vertex positions, metres.
  Eigen::Matrix3Xi triangles; ///< 3 x T vertex indices.
};

/// Default weld tolerance, relative to the diagonal of the mesh's bounding box:
/// well above the rounding of single-precision exports (STL stores floats,
/// about 1.2e-7 relative), well below any feature a grasp can tell apart.
inline constexpr double kDefaultWeldTolerance = 1e-6;

/// What WeldVertices did.
struct WeldReport {
  double tolerance = 0.0;     ///< absolute tolerance used, in the mesh's units.
  int merged_exact = 0;       ///< vertices merged into one at exactly their position.
  int welded = 0;             ///< vertices merged into one at a different position within tolerance.
  int dropped_triangles = 0;  ///< triangles that became degenerate (a repeated vertex).
};

/// Reads every triangle of every mesh of a file that assimp can import
/// (OBJ, STL, PLY, OFF, DAE, glTF, ...), in the file's units, and welds
/// vertices within kDefaultWeldTolerance (WeldVertices). `report`, if given,
/// receives what was welded; without it, a weld of distinct positions is
/// reported as one line on stderr ("FILE: mesh: welded N vertices ...").
/// @throws std::runtime_error "FILE: mesh: problem" if unreadable, without
/// triangles, or with a non-finite vertex.
TriangleMesh LoadTriangleMesh(const std::string& path, WeldReport* report = nullptr);

/// Merges vertices closer than `relative_tolerance` times the bounding-box
/// diagonal (each into the first such vertex in index order; 0: only exactly
/// equal positions) and drops triangles that become degenerate (repeated
/// indices). Seams whose vertices differ only by rounding (1e-16 against 0)
/// thus close, while a truly open surface stays open.
/// @throws std::invalid_argument naming the vertex if one is not finite.
TriangleMesh WeldVertices(const TriangleMesh& mesh,
                          double relative_tolerance = kDefaultWeldTolerance,
                          WeldReport* report = nullptr);

/// An empty string if every undirected edge is shared by exactly two triangles that
/// traverse it in opposite directions (a closed, consistently oriented, edge-manifold
/// surface); otherwise a short description of the first defect found.
std::string DescribeClosednessDefect(const TriangleMesh& mesh);

/// Volume and volume centroid of a closed mesh (divergence theorem over
/// signed tetrahedra); a negative volume means the triangles face inward.
struct MassProperties {
  double volume = 0.0;                                 ///< m^3, signed.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< volume centroid c.
};

/// Signed volume and volume centroid of @p mesh.
MassProperties ComputeMassProperties(const TriangleMesh& mesh);

/// Reverses the orientation of every triangle.
void FlipTriangles(TriangleMesh* mesh);

/// Applies v <- X * diag(scale) * v to every vertex.
TriangleMesh TransformMesh(const TriangleMesh& mesh, const Eigen::Isometry3d& X,
                           const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

/// A point on a mesh surface closest to a query point.
struct SurfacePoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< Closest surface point.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   ///< Inward unit normal there.
  double signed_distance = 0.0;  ///< > 0 if the query is outside the solid, < 0 inside.
  int triangle = -1;             ///< Index of the triangle holding @p position.
};

/// Closest-point queries on a closed, outward-oriented mesh. The normal of a point
/// on an edge or vertex is the angle-weighted pseudo-normal, which also gives the
/// sign of the distance. Immutable after construction; safe to query from many threads.
class MeshDistanceField {
 public:
  /// Builds the tree. @pre @p mesh is closed and outward oriented.
  explicit MeshDistanceField(const TriangleMesh& mesh);
  ~MeshDistanceField();
  MeshDistanceField(const MeshDistanceField&) = delete;
  MeshDistanceField& operator=(const MeshDistanceField&) = delete;

  /// The surface point closest to @p query (object frame).
  SurfacePoint Closest(const Eigen::Vector3d& query) const;

  /// Like Closest(), but may return false without a result if the surface is
  /// farther than @p max_distance from @p query (faster for small bounds).
  bool ClosestWithin(const Eigen::Vector3d& query, double max_distance,
                     SurfacePoint* result) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cograsp
