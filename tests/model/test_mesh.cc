#include "cograsp/model/mesh.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "cograsp/model/object.h"
#include "cograsp/test_support/support.h"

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

// ASCII STL of MakeBox(h) shifted by +h (so one corner sits at the origin),
// one facet per triangle with its own copies of the corners, as CAD exports
// write them. Every coordinate that is 0 is written as `zero` in facets of odd
// index: the seams then differ only by rounding when zero is 1e-16. Facets
// listed in `skip` are left out (an open surface).
std::string BoxStl(const Vector3d& h, const std::string& zero, const std::vector<int>& skip = {}) {
  const TriangleMesh box = MakeBox(h);
  std::ostringstream stl;
  stl.precision(17);
  stl << "solid box\n";
  for (int t = 0; t < box.triangles.cols(); ++t) {
    if (std::find(skip.begin(), skip.end(), t) != skip.end()) continue;
    stl << " facet normal 0 0 0\n  outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const Vector3d p = box.vertices.col(box.triangles(k, t)) + h;
      stl << "   vertex";
      for (int d = 0; d < 3; ++d) {
        if (p[d] == 0.0 && t % 2 == 1) {
          stl << ' ' << zero;
        } else {
          stl << ' ' << p[d];
        }
      }
      stl << "\n";
    }
    stl << "  endloop\n endfacet\n";
  }
  stl << "endsolid box\n";
  return stl.str();
}

TEST(MeshWeld, SeamsThatDifferByRoundingLoadClosed) {
  const test::ScratchDir dir("cograsp_mesh_weld");
  const Vector3d h(0.05, 0.03, 0.02);
  // Before the tolerance weld such a file loaded as an open surface.
  WeldReport report;
  const TriangleMesh mesh = LoadTriangleMesh(dir.Write("seam.stl", BoxStl(h, "1e-16")), &report);
  EXPECT_GT(report.welded, 0);
  EXPECT_NEAR(report.tolerance, kDefaultWeldTolerance * (2 * h).norm(), 1e-12);
  EXPECT_EQ(report.dropped_triangles, 0);
  EXPECT_EQ(mesh.vertices.cols(), 8);
  EXPECT_EQ(mesh.triangles.cols(), 12);
  EXPECT_EQ(DescribeClosednessDefect(mesh), "");
  // assimp reads single precision: the volume to float accuracy.
  EXPECT_NEAR(ComputeMassProperties(mesh).volume, 8 * h.prod(), 1e-6 * 8 * h.prod());
  // The object loader accepts it as a closed volume.
  const Object object = LoadObject(dir.path() + "/seam.stl");
  EXPECT_NEAR(object.volume(), 8 * h.prod(), 1e-6 * 8 * h.prod());
}

TEST(MeshWeld, ExactSeamsWeldNothingBeyondExactMerges) {
  const test::ScratchDir dir("cograsp_mesh_weld");
  WeldReport report;
  const TriangleMesh mesh =
      LoadTriangleMesh(dir.Write("exact.stl", BoxStl(Vector3d(0.05, 0.03, 0.02), "0")), &report);
  EXPECT_EQ(report.welded, 0);
  EXPECT_EQ(mesh.vertices.cols(), 8);
  EXPECT_EQ(DescribeClosednessDefect(mesh), "");
}

TEST(MeshWeld, TrulyOpenSurfacesStayOpen) {
  const test::ScratchDir dir("cograsp_mesh_weld");
  // Rounded seams and one missing facet: welding closes the seams, not the hole.
  const std::string path = dir.Write("open.stl", BoxStl(Vector3d(0.05, 0.03, 0.02), "1e-16", {3}));
  WeldReport report;
  const TriangleMesh mesh = LoadTriangleMesh(path, &report);
  EXPECT_GT(report.welded, 0);
  EXPECT_NE(DescribeClosednessDefect(mesh).find("open surface"), std::string::npos);
  EXPECT_THROW(LoadObject(path), std::runtime_error);
}

TEST(MeshWeld, ToleranceIsRelativeToTheMeshSize) {
  // Two triangles sharing an edge whose copies differ by 1e-4 of the size:
  // welded at tolerance 1e-3, kept apart at 1e-6 (the default) and at 0.
  for (const double size : {1e-3, 1.0, 1e3}) {
    TriangleMesh pair;
    pair.vertices.resize(3, 6);
    pair.vertices << 0, 1, 0, 1, 0, 1,
                     0, 0, 1, 0, 1, 1,
                     0, 0, 0, 0, 0, 0;
    pair.vertices(0, 3) += 1e-4;
    pair.vertices *= size;
    pair.triangles.resize(3, 2);
    pair.triangles << 0, 3,
                      1, 5,
                      2, 4;
    WeldReport loose, strict, none;
    EXPECT_EQ(WeldVertices(pair, 1e-3, &loose).vertices.cols(), 4) << size;
    EXPECT_EQ(loose.welded, 1) << size;        // the shifted copy of (1, 0, 0)
    EXPECT_EQ(loose.merged_exact, 1) << size;  // the exact copy of (0, 1, 0)
    EXPECT_EQ(WeldVertices(pair, kDefaultWeldTolerance, &strict).vertices.cols(), 5) << size;
    EXPECT_EQ(strict.welded, 0) << size;
    EXPECT_EQ(strict.merged_exact, 1) << size;
    EXPECT_EQ(WeldVertices(pair, 0.0, &none).vertices.cols(), 5) << size;
    EXPECT_EQ(none.welded, 0) << size;
  }
}

TEST(MeshWeld, NonFiniteVerticesAreRefused) {
  TriangleMesh m = MakeBox(Vector3d::Ones());
  m.vertices(1, 2) = std::nan("");
  EXPECT_THROW(WeldVertices(m), std::invalid_argument);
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
