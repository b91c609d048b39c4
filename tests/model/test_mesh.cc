#include "cograsp/model/mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cograsp/model/object.h"
#include "cograsp/test_support/support.h"

namespace cograsp {
// This file's own namespace: the suite compiles the model unit tests as one unity
// build (cmake/CograspHelpers.cmake), where file-local names must not clash.
namespace mesh_test {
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

// --- Mesh files: what loads, and what the screens before assimp refuse -------

// The unit tetrahedron, faces counter-clockwise seen from outside; volume 1/6.
constexpr float kTetVertices[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
constexpr int kTetFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("test text lacks '" + from + "'");
  return text.replace(at, from.size(), to);
}

// "V" lines and "3 a b c" lines of the tetrahedron (OFF and ascii PLY bodies).
std::string TetLines() {
  std::string out;
  for (const auto& v : kTetVertices) {
    out += std::to_string(int(v[0])) + " " + std::to_string(int(v[1])) + " " +
           std::to_string(int(v[2])) + "\n";
  }
  for (const auto& f : kTetFaces) {
    out += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) +
           "\n";
  }
  return out;
}

std::string PlyHeader(const std::string& format, const std::string& vertex_properties,
                      int faces = 4) {
  return "ply\nformat " + format + " 1.0\nelement vertex 4\n" + vertex_properties +
         "element face " + std::to_string(faces) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
}

const std::string kXyz = "property float x\nproperty float y\nproperty float z\n";
const std::string kTetPly = PlyHeader("ascii", kXyz) + TetLines();
const std::string kTetOff = "OFF\n4 4 6\n" + TetLines();

// Appends @p value's bytes, most significant first if @p big_endian.
template <class T>
void Put(std::string* out, T value, bool big_endian) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  const std::uint16_t one = 1;
  const bool host_big = *reinterpret_cast<const unsigned char*>(&one) == 0;
  if (big_endian != host_big) std::reverse(bytes, bytes + sizeof(T));
  out->append(bytes, sizeof(T));
}

// A binary PLY body of the tetrahedron: optional uchar flag, float x y z per
// vertex, uchar 3 and int indices per face; the first @p faces faces.
std::string TetPlyBinary(bool big_endian, int flag = -1, int faces = 4) {
  std::string out;
  for (const auto& v : kTetVertices) {
    if (flag >= 0) Put<std::uint8_t>(&out, static_cast<std::uint8_t>(flag), big_endian);
    for (const float c : v) Put(&out, c, big_endian);
  }
  for (int f = 0; f < faces; ++f) {
    Put<std::uint8_t>(&out, 3, big_endian);
    for (const int i : kTetFaces[f]) Put<std::int32_t>(&out, i, big_endian);
  }
  return out;
}

// The unit cube of quadrilaterals, vertex i at (i & 1, i & 2, i & 4) / {1, 2, 4}.
const std::string kCubeOffBody =
    "0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
    "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";

std::string BinaryStl() {
  std::string out(80, ' ');
  Put<std::uint32_t>(&out, 4, false);
  for (const auto& f : kTetFaces) {
    for (int k = 0; k < 3; ++k) Put<float>(&out, 0.0f, false);  // normal: assimp computes it
    for (const int i : f) {
      for (const float c : kTetVertices[i]) Put(&out, c, false);
    }
    Put<std::uint16_t>(&out, 0, false);
  }
  return out;
}

std::string AsciiStl() {
  std::string out = "solid tet\n";
  for (const auto& f : kTetFaces) {
    out += " facet normal 0 0 0\n  outer loop\n";
    for (const int i : f) {
      out += "   vertex " + std::to_string(kTetVertices[i][0]) + " " +
             std::to_string(kTetVertices[i][1]) + " " + std::to_string(kTetVertices[i][2]) + "\n";
    }
    out += "  endloop\n endfacet\n";
  }
  return out + "endsolid tet\n";
}

struct GoodMeshCase {
  const char* file;  // its extension picks the format
  std::string contents;
  int vertices;
  int triangles;
  double volume;
};

TEST(MeshFile, WellFormedFilesOfEveryFormatLoad) {
  const test::ScratchDir dir("cograsp_mesh_file");
  std::string crlf_ply = kTetPly;
  for (std::size_t at = 0; (at = crlf_ply.find('\n', at)) != std::string::npos; at += 2) {
    crlf_ply.insert(at, "\r");
  }
  const std::string flag_header =
      PlyHeader("binary_little_endian", "property uchar flags\n" + kXyz);
  std::string flag_header_crlf = flag_header;
  for (std::size_t at = 0; (at = flag_header_crlf.find('\n', at)) != std::string::npos; at += 2) {
    flag_header_crlf.insert(at, "\r");
  }
  const std::vector<GoodMeshCase> cases = {
      {"tet.ply", kTetPly, 4, 4, 1.0 / 6},
      {"tet_crlf.ply", crlf_ply, 4, 4, 1.0 / 6},
      {"tet_no_final_newline.ply", kTetPly.substr(0, kTetPly.size() - 1), 4, 4, 1.0 / 6},
      {"tet_extras.ply",
       "ply\nformat ascii 1.0\ncomment made by hand\nobj_info none\nelement vertex 4\n" + kXyz +
           "property float nx\ncomment normals end\nelement face 4\nproperty uchar red\n"
           "property list uchar int vertex_indices\nproperty list uchar float texcoord\n"
           "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n"
           "0 0 0 1\n1 0 0 1\n0 1 0 1\n0 0 1 1\n"
           "7 3 0 2 1 6 0 0 0 0 0 0\n7 3 0 1 3 6 0 0 0 0 0 0\n"
           "7 3 0 3 2 6 0 0 0 0 0 0\n7 3 1 2 3 6 0 0 0 0 0 0\n0 1\n",
       4, 4, 1.0 / 6},
      {"tet_le.ply", PlyHeader("binary_little_endian", kXyz) + TetPlyBinary(false), 4, 4, 1.0 / 6},
      {"tet_be.ply", PlyHeader("binary_big_endian", kXyz) + TetPlyBinary(true), 4, 4, 1.0 / 6},
      // A first data byte 0x0A after "\r\n" is read as data.
      {"tet_flag.ply", flag_header_crlf + TetPlyBinary(false, 10), 4, 4, 1.0 / 6},
      {"tet_flag_not_0a.ply", flag_header + TetPlyBinary(false, 9), 4, 4, 1.0 / 6},
      {"tet.off", kTetOff, 4, 4, 1.0 / 6},
      {"tet_glued.off", "OFF4 4 0\n" + TetLines(), 4, 4, 1.0 / 6},  // as ModelNet writes it
      {"cube.off", "# a cube\nOFF\n# counts\n8 6 0\n\n" + kCubeOffBody, 8, 12, 1.0},
      {"cube_colours.off",  // RGBA per vertex, a face colour
       "COFF\n8 6 0\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n0 1 0 0 0 1 1\n1 1 0 1 1 1 1\n"
       "0 0 1 1 0 0 1\n1 0 1 1 0 0 1\n0 1 1 1 0 0 1\n1 1 1 1 0 0 1\n" +
           Replace(kCubeOffBody.substr(kCubeOffBody.find("4 ")), "4 1 3 7 5\n",
                   "4 1 3 7 5 0.5 0.5 0.5\n"),
       8, 12, 1.0},
      {"tet.stl", AsciiStl(), 4, 4, 1.0 / 6},
      {"tet_binary.stl", BinaryStl(), 4, 4, 1.0 / 6},
      {"tet.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n", 4, 4,
       1.0 / 6},
      {"TET.PLY", kTetPly, 4, 4, 1.0 / 6},  // extensions in any case
  };
  for (const GoodMeshCase& c : cases) {
    SCOPED_TRACE(c.file);
    TriangleMesh mesh;
    ASSERT_NO_THROW(mesh = LoadTriangleMesh(dir.Write(c.file, c.contents)));
    EXPECT_EQ(mesh.vertices.cols(), c.vertices);
    EXPECT_EQ(mesh.triangles.cols(), c.triangles);
    EXPECT_EQ(DescribeClosednessDefect(mesh), "");
    EXPECT_NEAR(ComputeMassProperties(mesh).volume, c.volume, 1e-6);
  }
}

struct BadMeshCase {
  const char* file;  // its extension picks the format
  std::string contents;
  const char* problem;  // expected after "FILE: mesh: "
};

// Each file is refused with one line naming it, before assimp reads it (a hang
// would end the test at ctest's time-out, an abort() would end the process).
TEST(MeshFile, MalformedFilesAreRefusedWithOneLineNamingTheFile) {
  const test::ScratchDir dir("cograsp_mesh_file");
  const std::string ascii = PlyHeader("ascii", kXyz);
  const std::string little = PlyHeader("binary_little_endian", kXyz);
  std::string nul_off = kTetOff;
  nul_off[10] = '\0';
  const std::vector<BadMeshCase> cases = {
      // PLY header. assimp reads a header without end_header forever.
      {"no_end_header.ply", Replace(kTetPly, "end_header\n", ""),
       "PLY line 9: unknown header line '0'"},
      {"cut_header.ply", ascii.substr(0, 60),
       "PLY header: no end_header line within the first 65536 bytes"},
      {"long_header.ply", "ply\nformat ascii 1.0\n" + std::string(70000, 'c') + "\n",
       "PLY header: no end_header line within the first 65536 bytes"},
      {"magic.ply", "plx\n" + ascii.substr(4) + TetLines(),
       "PLY line 1: the first line must be 'ply', not 'plx'"},
      {"format.ply", Replace(kTetPly, "ascii 1.0", "ascii 2.0"),
       "PLY line 2: expected 'format ascii|binary_little_endian|binary_big_endian 1.0'"},
      {"type.ply", Replace(kTetPly, "float y", "flot y"),
       "PLY line 5: unknown property type 'flot'"},
      {"count_type.ply", Replace(kTetPly, "list uchar", "list float"),
       "PLY line 8: a list's length type must be an integer type, not 'float'"},
      {"property_after_comment.ply",
       Replace(kTetPly, "property float y", "comment\nproperty float y"),
       "PLY line 6: a property line must follow its element line or another property line"},
      {"element.ply", Replace(kTetPly, "element face", "element range_grid"),
       "PLY line 7: element 'range_grid' is not read (vertex, face and edge are)"},
      {"huge_count.ply", Replace(kTetPly, "vertex 4", "vertex 4294967297"),
       "PLY line 3: element count '4294967297' is not an integer in 0..2147483647"},
      {"no_faces.ply", "ply\nformat ascii 1.0\nelement vertex 4\n" + kXyz + "end_header\n",
       "PLY header: a mesh needs a vertex and a face element"},
      {"no_z.ply", Replace(kTetPly, "property float z\n", ""),
       "PLY header: element vertex has no property z"},
      {"scalar_indices.ply",
       Replace(kTetPly, "list uchar int vertex_indices", "int vertex_indices"),
       "PLY line 8: a face's vertex_indices must be a list of integers"},
      {"control.ply", Replace(kTetPly, "vertex 4", "vertex\f4"),
       "PLY line 3: control character in the header"},
      // ascii PLY data.
      {"few_faces.ply", PlyHeader("ascii", kXyz, 1000) + TetLines(),
       "PLY data ends after 4 of 1000 face elements"},
      {"index.ply", Replace(kTetPly, "3 1 2 3", "3 1 2 4"),
       "PLY line 17 (face 3): vertex index 4 is not below the vertex count 4"},
      {"two_corners.ply", Replace(kTetPly, "3 1 2 3", "2 1 2"),
       "PLY line 17 (face 3): a face needs at least 3 vertex indices, not 2"},
      {"nan.ply", Replace(kTetPly, "\n1 0 0\n", "\n1 nan 0\n"),
       "PLY line 11 (vertex 1): 'nan' is not a finite number"},
      {"overflow.ply", Replace(kTetPly, "\n1 0 0\n", "\n1 0 1e999\n"),
       "PLY line 11 (vertex 1): '1e999' is not a finite number"},
      {"list_count.ply", Replace(kTetPly, "3 1 2 3", "300 1 2 3"),
       "PLY line 17 (face 3): '300' is not an integer of type uchar"},
      {"short_line.ply", Replace(kTetPly, "\n1 0 0\n", "\n1 0\n"),
       "PLY line 11 (vertex 1): fewer values than its properties declare"},
      {"long_line.ply", Replace(kTetPly, "\n1 0 0\n", "\n1 0 0 0\n"),
       "PLY line 11 (vertex 1): more values than its properties declare"},
      {"blank.ply", Replace(kTetPly, "0 0 1\n", "0 0 1\n\n"), "PLY line 14 (face 0): blank line"},
      {"trailing.ply", kTetPly + "0 0 0\n", "PLY line 18: data after the last element"},
      {"trailing_after_blanks.ply", kTetPly + "\n \n0\n",
       "PLY line 20: data after the last element"},
      {"texcoord.ply",
       Replace(kTetPly, "vertex_indices\n",
               "vertex_indices\nproperty list uchar float texcoord\n") +
           "",
       "PLY line 15 (face 0): fewer values than its properties declare"},
      {"texcoord_corners.ply",
       Replace(Replace(kTetPly, "vertex_indices\n",
                       "vertex_indices\nproperty list uchar float texcoord\n"),
               "3 0 2 1\n", "3 0 2 1 6 0 0 0 0 0 0 0 0\n"),
       "PLY line 15 (face 0): more values than its properties declare"},
      {"texcoord_two_per_corner.ply",
       Replace(Replace(kTetPly, "vertex_indices\n",
                       "vertex_indices\nproperty list uchar float texcoord\n"),
               "3 0 2 1\n", "3 0 2 1 7 0 0 0 0 0 0 0\n"),
       "PLY line 15 (face 0): texcoord holds 7 numbers for 3 corners (two per corner)"},
      // Binary PLY data: assimp reads past the file's end as if it held data.
      {"short_le.ply", little + TetPlyBinary(false, -1, 3),
       "PLY data ends in face 3 of 4 (the header declares more than the file holds)"},
      {"cut_le.ply", (little + TetPlyBinary(false)).substr(0, little.size() + 48 + 3 * 13 + 5),
       "PLY data ends in face 3 of 4 (the header declares more than the file holds)"},
      {"nan_le.ply",
       little + Replace(TetPlyBinary(false), std::string("\0\0\x80\x3f", 4),
                        std::string("\0\0\xc0\x7f", 4)),
       "PLY vertex 1 (from byte 181): a value is not finite"},
      {"first_byte_0a.ply",
       PlyHeader("binary_little_endian", "property uchar flags\n" + kXyz) + TetPlyBinary(false, 10),
       "PLY data: the first byte is 0x0A, which assimp drops after an end_header line ending in "
       "\\n (end the header lines with \\r\\n)"},
      // OFF. assimp aborts in post-processing on a face list shorter than its count.
      {"few_faces.off", Replace(kTetOff, "3 1 2 3\n", ""), "OFF: the file ends after 3 of 4 faces"},
      {"few_vertices.off", Replace(kTetOff, "4 4 6", "100 4 6"),
       "OFF: the file ends after 8 of 100 vertices"},
      {"keyword.off", Replace(kTetOff, "OFF", "OFX"),
       "OFF line 1: expected the keyword [ST][C][N]OFF (4OFF and nOFF are not read), found 'OFX'"},
      {"homogeneous.off", Replace(kTetOff, "OFF", "4OFF"),
       "OFF line 1: expected the keyword [ST][C][N]OFF (4OFF and nOFF are not read), found '4OFF'"},
      {"counts.off", Replace(kTetOff, "4 4 6", "4 x 6"),
       "OFF line 2: expected the vertex, face and edge counts, found 'x'"},
      {"no_faces.off", Replace(kTetOff, "4 4 6", "4 0 6"),
       "OFF: the header counts no vertices or no faces"},
      {"index.off", Replace(kTetOff, "3 1 2 3", "3 1 2 7"),
       "OFF line 10: face 3: vertex index '7' is not in 0..3"},
      {"negative_index.off", Replace(kTetOff, "3 1 2 3", "3 1 2 -1"),
       "OFF line 10: face 3: vertex index '-1' is not in 0..3"},
      {"corners.off", Replace(kTetOff, "3 1 2 3", "2 1 2"),
       "OFF line 10: face 3: expected a corner count in 3..9, found '2'"},
      {"many_corners.off", Replace(kTetOff, "3 1 2 3", "10 1 2 3 1 2 3 1 2 3 1"),
       "OFF line 10: face 3: expected a corner count in 3..9, found '10'"},
      {"few_indices.off", Replace(kTetOff, "3 1 2 3", "4 1 2 3"),
       "OFF line 10: face 3: fewer than 4 vertex indices"},
      {"xyz.off", Replace(kTetOff, "\n1 0 0\n", "\n1 0\n"),
       "OFF line 4: vertex 1: expected at least 3 numbers"},
      {"colour.off", Replace(Replace(kTetOff, "OFF", "COFF"), "\n1 0 0\n", "\n1 0 0 0.5\n"),
       "OFF line 3: vertex 0: expected at least 7 numbers"},
      {"infinite.off", Replace(kTetOff, "\n1 0 0\n", "\n1 0 -1e999\n"),
       "OFF line 4: vertex 1: '-1e999' is not a finite number"},
      {"comment_in_body.off", Replace(kTetOff, "\n1 0 0\n", "\n# vertex 1\n1 0 0\n"),
       "OFF line 4: vertex 1: '#' is not a finite number"},
      {"long_line.off", Replace(kTetOff, "\n1 0 0\n", "\n1 0 0" + std::string(5000, ' ') + "\n"),
       "OFF line 4: longer than 4095 bytes"},
      {"nul.off", nul_off, "OFF: a NUL byte (not a text file)"},
      // Any format: assimp would guess it from the content.
      {"tet.unknown", kTetPly,
       "unknown extension '.unknown' (the extension names the mesh format)"},
      {"tet", kTetPly, "no extension (the extension names the mesh format)"},
  };
  for (const BadMeshCase& c : cases) {
    SCOPED_TRACE(c.file);
    const std::string path = dir.Write(c.file, c.contents);
    try {
      LoadTriangleMesh(path);
      ADD_FAILURE() << "loaded";
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(path + ": mesh: " + c.problem, 0), 0u) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace mesh_test
}  // namespace cograsp
