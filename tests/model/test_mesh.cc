#include "cograsp/model/mesh.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace cograsp {
namespace {

using Eigen::Vector3d;

// An axis-aligned box of half extents h centred at the origin, outward triangles.
TriangleMesh MakeBox(const Vector3d& h) {
  TriangleMesh m;
  m.vertices.resize(3, 8);
  for (int i = 0; i < 8; ++i) {
    m.vertices.col(i) = Vector3d((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                                 (i & 4) ? h.z() : -h.z());
  }
  m.triangles.resize(3, 12);
  m.triangles << 0, 0, 4, 4, 0, 0, 1, 1, 2, 2, 0, 0,
                 2, 3, 5, 7, 1, 5, 3, 7, 6, 7, 4, 6,
                 3, 1, 7, 6, 5, 4, 7, 5, 7, 3, 6, 2;
  return m;
}

// Signed distance to the same box, computed analytically.
double BoxSdf(const Vector3d& p, const Vector3d& h) {
  const Vector3d q = p.cwiseAbs() - h;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

TEST(Mesh, BoxMassPropertiesAreAnalytic) {
  const Vector3d h(0.2, 0.05, 0.05);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Vector3d(1.0, -2.0, 0.5);
  const MassProperties props = ComputeMassProperties(TransformMesh(MakeBox(h), X));
  EXPECT_NEAR(props.volume, 8 * h.prod(), 1e-12);
  EXPECT_TRUE(props.centroid.isApprox(X.translation(), 1e-12));
}

TEST(Mesh, TetrahedronVolumeAndCentroid) {
  TriangleMesh m;
  m.vertices.resize(3, 4);
  m.vertices << 0, 1, 0, 0,
                0, 0, 1, 0,
                0, 0, 0, 1;
  m.triangles.resize(3, 4);
  m.triangles << 0, 0, 0, 1,
                 2, 1, 3, 2,
                 1, 3, 2, 3;
  EXPECT_EQ(DescribeClosednessDefect(m), "");
  const MassProperties props = ComputeMassProperties(m);
  EXPECT_NEAR(props.volume, 1.0 / 6.0, 1e-12);
  EXPECT_TRUE(props.centroid.isApprox(Vector3d::Constant(0.25), 1e-12));
}

TEST(Mesh, ClosednessDefectsAreNamed) {
  TriangleMesh box = MakeBox(Vector3d::Ones());
  EXPECT_EQ(DescribeClosednessDefect(box), "");
  TriangleMesh open = box;
  open.triangles.conservativeResize(3, 11);
  EXPECT_NE(DescribeClosednessDefect(open).find("open surface"), std::string::npos);
  TriangleMesh flipped = box;
  std::swap(flipped.triangles(1, 0), flipped.triangles(2, 0));
  EXPECT_NE(DescribeClosednessDefect(flipped).find("non-manifold or inconsistently oriented"),
            std::string::npos);
  TriangleMesh doubled = box;
  doubled.triangles.conservativeResize(3, 24);
  doubled.triangles.rightCols(12) = box.triangles;
  EXPECT_NE(DescribeClosednessDefect(doubled), "");
}

TEST(Mesh, WeldMergesDuplicatesAndDropsDegenerateTriangles) {
  TriangleMesh soup;
  soup.vertices.resize(3, 4);
  soup.vertices << 0, 1, 0, 1,
                   0, 0, 1, 0,
                   0, 0, 0, 0;  // vertex 3 duplicates vertex 1
  soup.triangles.resize(3, 2);
  soup.triangles << 0, 1,
                    1, 3,
                    2, 2;  // the second triangle collapses after welding
  const TriangleMesh welded = WeldVertices(soup);
  EXPECT_EQ(welded.vertices.cols(), 3);
  EXPECT_EQ(welded.triangles.cols(), 1);
}

TEST(Mesh, FlipReversesTheVolumeSign) {
  TriangleMesh box = MakeBox(Vector3d::Ones());
  FlipTriangles(&box);
  EXPECT_NEAR(ComputeMassProperties(box).volume, -8.0, 1e-12);
}

TEST(MeshDistanceField, MatchesTheAnalyticBoxDistance) {
  const Vector3d h(0.2, 0.05, 0.05);
  const MeshDistanceField field(MakeBox(h));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int i = 0; i < 2000; ++i) {
    const Vector3d p(u(rng), u(rng) / 2, u(rng) / 2);
    const SurfacePoint s = field.Closest(p);
    EXPECT_NEAR(s.signed_distance, BoxSdf(p, h), 1e-12) << p.transpose();
    EXPECT_NEAR(BoxSdf(s.position, h), 0.0, 1e-12);
    EXPECT_NEAR(s.normal.norm(), 1.0, 1e-9);
    if (std::abs(s.signed_distance) > 1e-6) {
      // The inward normal points from an outside query toward the surface and
      // from the surface toward an inside query.
      const Vector3d toward = (s.position - p).normalized();
      EXPECT_NEAR(s.normal.dot(s.signed_distance > 0 ? toward : Vector3d(-toward)), 1.0, 1e-9);
    }
  }
}

TEST(MeshDistanceField, FaceNormalsPointInward) {
  const Vector3d h(0.2, 0.05, 0.05);
  const MeshDistanceField field(MakeBox(h));
  const SurfacePoint top = field.Closest(Vector3d(0.01, 0.0, 0.05));  // on the +z face
  EXPECT_NEAR(top.signed_distance, 0.0, 1e-15);
  EXPECT_TRUE(top.normal.isApprox(-Vector3d::UnitZ(), 1e-12));
  const SurfacePoint side = field.Closest(Vector3d(0.0, -0.07, 0.01));
  EXPECT_NEAR(side.signed_distance, 0.02, 1e-12);
  EXPECT_TRUE(side.normal.isApprox(Vector3d::UnitY(), 1e-12));
  SurfacePoint far;
  EXPECT_FALSE(field.ClosestWithin(Vector3d(0.0, 0.0, 0.2), 0.1, &far));
  EXPECT_TRUE(field.ClosestWithin(Vector3d(0.0, 0.0, 0.12), 0.1, &far));
  EXPECT_NEAR(far.signed_distance, 0.07, 1e-12);
}

}  // namespace
}  // namespace cograsp
