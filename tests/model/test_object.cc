#include "cograsp/model/object.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "cograsp/test_support/support.h"

namespace cograsp {
namespace {

using Eigen::Vector3d;

const char* kCubeObj =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
    "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";

// Expects LoadObject(path) to throw a message containing every string of @p parts.
void ExpectLoadError(const std::string& path, const std::vector<std::string>& parts) {
  try {
    LoadObject(path);
    ADD_FAILURE() << "no error for " << path;
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    for (const std::string& part : parts) {
      EXPECT_NE(message.find(part), std::string::npos) << message << " lacks " << part;
    }
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
  }
}

TEST(Object, ShippedBoxHasAnalyticProperties) {
  const Object box = LoadObject(test::ConfigPath("objects/box.yaml"));
  EXPECT_EQ(box.name(), "box");
  EXPECT_NEAR(box.volume(), 0.4 * 0.1 * 0.1, 1e-12);
  EXPECT_LT(box.center().norm(), 1e-12);
  EXPECT_NEAR(box.max_radius(), std::sqrt(0.2 * 0.2 + 0.05 * 0.05 * 2), 1e-12);
  EXPECT_NEAR(box.frame().max_radius, box.max_radius(), 0);
  EXPECT_TRUE(box.aabb().half_extents.isApprox(Vector3d(0.2, 0.05, 0.05), 1e-12));
  EXPECT_TRUE(box.obb().half_extents.isApprox(Vector3d(0.2, 0.05, 0.05), 1e-9));
  ASSERT_EQ(box.primitives().size(), 1u);
  EXPECT_EQ(box.primitives()[0].shape, Primitive::Shape::kBox);
  EXPECT_TRUE(box.primitives()[0].size.isApprox(Vector3d(0.4, 0.1, 0.1)));
  EXPECT_FALSE(box.friction().has_value());
  EXPECT_EQ(box.checksum().size(), 16u);
  const SurfacePoint p = box.ClosestPoint(Vector3d(0.1, 0.0, 0.08));
  EXPECT_NEAR(p.signed_distance, 0.03, 1e-12);
  EXPECT_TRUE(p.position.isApprox(Vector3d(0.1, 0.0, 0.05)));
  EXPECT_TRUE(p.normal.isApprox(-Vector3d::UnitZ()));
}

TEST(Object, BareMeshFileUsesItsOwnFrame) {
  test::ScratchDir dir;
  const Object cube = LoadObject(dir.Write("cube.obj", kCubeObj));
  EXPECT_EQ(cube.name(), "cube");
  EXPECT_NEAR(cube.volume(), 1.0, 1e-12);
  EXPECT_TRUE(cube.center().isApprox(Vector3d::Constant(0.5), 1e-12));
  EXPECT_NEAR(cube.max_radius(), std::sqrt(0.75), 1e-12);
  // No decomposition given: one oriented bounding box.
  ASSERT_EQ(cube.primitives().size(), 1u);
  EXPECT_TRUE(cube.primitives()[0].size.isApprox(Vector3d::Ones(), 1e-9));
  EXPECT_TRUE(cube.primitives()[0].X_OS.translation().isApprox(Vector3d::Constant(0.5), 1e-9));
}

TEST(Object, ReadsStlAndInwardFacingMeshes) {
  test::ScratchDir dir;
  // A tetrahedron with every facet facing inward: the loader flips it.
  const std::string stl =
      "solid t\n"
      "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
      "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 1 0 0\nendloop\nendfacet\n"
      "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\n"
      "facet normal 0 0 0\nouter loop\nvertex 1 0 0\nvertex 0 0 1\nvertex 0 1 0\nendloop\nendfacet\n"
      "endsolid t\n";
  const Object tet = LoadObject(dir.Write("tet.stl", stl));
  EXPECT_NEAR(tet.volume(), 1.0 / 6.0, 1e-9);
  EXPECT_TRUE(tet.center().isApprox(Vector3d::Constant(0.25), 1e-9));
  const SurfacePoint p = tet.ClosestPoint(Vector3d(0.1, 0.1, -0.5));
  EXPECT_NEAR(p.signed_distance, 0.5, 1e-9);
  EXPECT_TRUE(p.normal.isApprox(Vector3d::UnitZ(), 1e-9));
}

TEST(Object, ReadsOffAndPlyToo) {
  test::ScratchDir dir;
  const std::string verts = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n";
  const int faces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                            {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  std::string face_lines;
  for (const auto& f : faces) {
    face_lines += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " +
                  std::to_string(f[2]) + "\n";
  }
  const std::string off = "OFF\n8 12 0\n" + verts + face_lines;
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\n"
                          "property float y\nproperty float z\nelement face 12\n"
                          "property list uchar int vertex_indices\nend_header\n" +
                          verts + face_lines;
  for (const std::string& path : {dir.Write("cube.off", off), dir.Write("cube.ply", ply)}) {
    const Object cube = LoadObject(path);
    EXPECT_NEAR(cube.volume(), 1.0, 1e-9) << path;
    EXPECT_TRUE(cube.center().isApprox(Vector3d::Constant(0.5), 1e-9)) << path;
  }
}

TEST(Object, YamlScalePoseFrictionAndPrimitives) {
  test::ScratchDir dir;
  dir.Write("cube.obj", kCubeObj);
  const Object o = LoadObject(dir.Write("o.yaml",
      "name: slab\nmesh: cube.obj\nscale: [0.2, 0.1, 0.05]\n"
      "pose: {position: [1, 0, 0], rpy: [0, 0, 1.5707963267948966]}\nfriction: 0.7\n"
      "primitives:\n"
      "  - {type: cylinder, pose: {position: [1, 0, 0]}, radius: 0.05, length: 0.2}\n"
      "  - {type: sphere, radius: 0.01}\n"));
  EXPECT_EQ(o.name(), "slab");
  EXPECT_NEAR(o.volume(), 0.2 * 0.1 * 0.05, 1e-12);
  // Scaled centre (0.1, 0.05, 0.025), rotated 90 deg about z, shifted by x = 1.
  EXPECT_TRUE(o.center().isApprox(Vector3d(1 - 0.05, 0.1, 0.025), 1e-9));
  EXPECT_TRUE(o.aabb().half_extents.isApprox(Vector3d(0.05, 0.1, 0.025), 1e-9));
  ASSERT_TRUE(o.friction().has_value());
  EXPECT_DOUBLE_EQ(*o.friction(), 0.7);
  ASSERT_EQ(o.primitives().size(), 2u);
  EXPECT_EQ(o.primitives()[0].shape, Primitive::Shape::kCylinder);
  EXPECT_DOUBLE_EQ(o.primitives()[0].length, 0.2);
  EXPECT_EQ(o.primitives()[1].shape, Primitive::Shape::kSphere);
}

TEST(Object, BadInputsGiveOneLineErrorsNamingFileAndField) {
  test::ScratchDir dir;
  dir.Write("cube.obj", kCubeObj);
  // Open: the last triangle removed.
  std::string open = kCubeObj;
  open = open.substr(0, open.rfind("f 4 5 8"));
  const std::string open_path = dir.Write("open.obj", open);
  ExpectLoadError(open_path, {"open.obj", "mesh", "open surface"});
  // Non-manifold: a fin triangle glued to an edge (three triangles on one edge).
  const std::string fin = dir.Write("fin.obj", std::string(kCubeObj) + "v 2 0 0\nf 1 2 9\n");
  ExpectLoadError(fin, {"fin.obj", "mesh"});
  ExpectLoadError(dir.Write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), {"points.obj", "mesh"});
  ExpectLoadError(dir.Write("garbage.stl", "this is not a mesh"), {"garbage.stl", "mesh"});
  ExpectLoadError(dir.path() + "/missing.obj", {"missing.obj"});
  ExpectLoadError(dir.Write("a.yaml", "mesh: nowhere.obj\n"), {"a.yaml", "mesh", "nowhere.obj"});
  ExpectLoadError(dir.Write("b.yaml", "mesh: cube.obj\nscale: [0.1, 0, 0.1]\n"),
                  {"b.yaml", "scale", "degenerate"});
  ExpectLoadError(dir.Write("c.yaml", "mesh: cube.obj\nscale: -1\n"), {"c.yaml", "scale"});
  ExpectLoadError(dir.Write("d.yaml", "mesh: cube.obj\nfriction: rubber\n"),
                  {"d.yaml", "friction", "not a number"});
  ExpectLoadError(dir.Write("e.yaml", "mesh: cube.obj\ncolour: red\n"),
                  {"e.yaml", "colour", "unknown key"});
  ExpectLoadError(dir.Write("f.yaml", "mesh: cube.obj\nprimitives: [{type: cone}]\n"),
                  {"f.yaml", "primitives[0].type"});
  ExpectLoadError(dir.Write("g.yaml", "mesh: cube.obj\nprimitives: [{type: box, size: [1, 0, 1]}]\n"),
                  {"g.yaml", "primitives[0].size"});
  ExpectLoadError(dir.Write("h.yaml", "scale: 1\n"), {"h.yaml", "mesh", "missing"});
  ExpectLoadError(dir.Write("i.yaml", "mesh: [unclosed\n"), {"i.yaml", "yaml"});
  ExpectLoadError(dir.Write("j.yaml", "mesh: open.obj\n"), {"j.yaml", "mesh", "open surface"});
  ExpectLoadError(dir.Write("k.yaml", "mesh: cube.obj\npose: {position: [0, 0]}\n"),
                  {"k.yaml", "pose.position"});
}

TEST(Object, FlatClosedMeshHasNoVolume) {
  test::ScratchDir dir;
  // Two triangles back to back: closed and manifold, but flat.
  ExpectLoadError(dir.Write("flat.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 3 2\n"),
                  {"flat.obj", "mesh"});
}

}  // namespace
}  // namespace cograsp

namespace cograsp {
namespace {

// The shipped aeroplane: closed, and its volume is the sum of its parts computed
// independently from the generator's dimensions (octagonal frusta and prisms).
TEST(Object, ShippedAeroplaneIsClosedWithTheDesignedVolume) {
  const Object plane = LoadObject(test::ConfigPath("objects/aeroplane.yaml"));
  EXPECT_EQ(plane.name(), "aeroplane");
  // Octagon of circumradius r: area 2 sqrt(2) r^2. Frustum of similar sections:
  // L/3 (A1 + A2 + sqrt(A1 A2)).
  auto octagon = [](double r) { return 2 * std::sqrt(2.0) * r * r; };
  auto frustum = [&](double l, double r1, double r2) {
    return l / 3 * (octagon(r1) + octagon(r2) + std::sqrt(octagon(r1) * octagon(r2)));
  };
  const double fuselage = frustum(0.07, 0.012, 0.042) + frustum(0.07, 0.042, 0.055) +
                          octagon(0.055) * 0.53 + frustum(0.13, 0.055, 0.025);
  const double apothem = 0.055 * std::cos(M_PI / 8);
  // A prism of constant thickness whose chord tapers linearly: thickness * trapezoid.
  auto fin = [](double thick, double length, double root, double tip) {
    return thick * length * (root + tip) / 2;
  };
  const double parts = 2 * fin(0.024, 0.40 - apothem, 0.15, 0.10) +
                       2 * fin(0.016, 0.15 - apothem, 0.10, 0.06) +
                       fin(0.016, 0.16 - apothem, 0.10, 0.05);
  EXPECT_NEAR(plane.volume(), fuselage + parts, 1e-9);
  EXPECT_NEAR(plane.aabb().half_extents.x(), 0.40, 1e-6);  // assimp reads floats
  EXPECT_NEAR(plane.aabb().half_extents.z(), 0.40, 1e-6);
  EXPECT_EQ(plane.primitives().size(), 8u);
  // The centroid lies on the symmetry plane z = 0.
  EXPECT_NEAR(plane.center().z(), 0.0, 1e-9);
  EXPECT_GT(plane.max_radius(), 0.40);
}

}  // namespace
}  // namespace cograsp
