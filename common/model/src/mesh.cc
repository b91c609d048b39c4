#include "cograsp/model/mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <spdlog/spdlog.h>

namespace cograsp {
namespace {

using Eigen::Vector3d;

void AppendNodeMeshes(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent,
                      std::vector<Vector3d>* points, std::vector<Eigen::Vector3i>* faces) {
  const aiMatrix4x4 transform = parent * node->mTransformation;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    const int base = static_cast<int>(points->size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = transform * mesh->mVertices[v];
      points->emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      faces->emplace_back(base + static_cast<int>(face.mIndices[0]),
                          base + static_cast<int>(face.mIndices[1]),
                          base + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) {
    AppendNodeMeshes(scene, node->mChildren[c], transform, points, faces);
  }
}

}  // namespace

TriangleMesh LoadTriangleMesh(const std::string& path, WeldReport* report) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "cannot read file";
    throw std::runtime_error(path + ": mesh: " + why);
  }
  std::vector<Vector3d> points;
  std::vector<Eigen::Vector3i> faces;
  AppendNodeMeshes(scene, scene->mRootNode, aiMatrix4x4(), &points, &faces);
  if (faces.empty()) throw std::runtime_error(path + ": mesh: no triangles");
  TriangleMesh mesh;
  mesh.vertices.resize(3, static_cast<int>(points.size()));
  for (size_t i = 0; i < points.size(); ++i) mesh.vertices.col(i) = points[i];
  mesh.triangles.resize(3, static_cast<int>(faces.size()));
  for (size_t i = 0; i < faces.size(); ++i) mesh.triangles.col(i) = faces[i];
  WeldReport weld;
  try {
    mesh = WeldVertices(mesh, kDefaultWeldTolerance, &weld);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": mesh: " + e.what());
  }
  if (report != nullptr) {
    *report = weld;
  } else if (weld.welded > 0) {
    spdlog::warn("{}: mesh: welded {} vertices within {} of another (seams that differ by rounding)",
                 path, weld.welded, weld.tolerance);
  }
  if (mesh.triangles.cols() == 0) throw std::runtime_error(path + ": mesh: no triangles");
  return mesh;
}

TriangleMesh WeldVertices(const TriangleMesh& mesh, double relative_tolerance,
                          WeldReport* report) {
  const int n_vertices = static_cast<int>(mesh.vertices.cols());
  for (int v = 0; v < n_vertices; ++v) {
    if (!mesh.vertices.col(v).allFinite()) {
      throw std::invalid_argument("vertex " + std::to_string(v) + " is not finite");
    }
  }
  for (int t = 0; t < mesh.triangles.cols(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int i = mesh.triangles(k, t);
      if (i < 0 || i >= n_vertices) {
        throw std::invalid_argument("triangle " + std::to_string(t) + " names vertex " +
                                    std::to_string(i) + " of " + std::to_string(n_vertices));
      }
    }
  }
  WeldReport local;
  WeldReport& r = report != nullptr ? *report : local;
  r = WeldReport();
  Vector3d lo = Vector3d::Zero();
  double tolerance = 0.0;
  if (n_vertices > 0) {
    lo = mesh.vertices.rowwise().minCoeff();
    const double diagonal = (mesh.vertices.rowwise().maxCoeff() - lo).norm();
    tolerance = std::max(0.0, relative_tolerance) * diagonal;
  }
  r.tolerance = tolerance;
  // Kept vertices bucketed in cubes of side `tolerance` (offset from the
  // lower corner, so cell indices stay below 1/relative_tolerance): a vertex
  // within tolerance of a kept one lies in one of the 27 cubes around it.
  using Cell = std::array<long long, 3>;
  auto cell_of = [&](const Vector3d& p) {
    Cell c{0, 0, 0};
    if (tolerance > 0.0) {
      for (int k = 0; k < 3; ++k) c[k] = static_cast<long long>(std::floor((p[k] - lo[k]) / tolerance));
    }
    return c;
  };
  std::map<Cell, std::vector<int>> kept_in_cell;
  std::map<std::tuple<double, double, double>, int> exact;  // used when tolerance == 0
  std::vector<int> remap(n_vertices);
  std::vector<Vector3d> kept;
  for (int v = 0; v < n_vertices; ++v) {
    const Vector3d p = mesh.vertices.col(v);
    int found = -1;
    if (tolerance > 0.0) {
      const Cell c = cell_of(p);
      double best = tolerance * tolerance;
      for (long long dx = -1; dx <= 1; ++dx) {
        for (long long dy = -1; dy <= 1; ++dy) {
          for (long long dz = -1; dz <= 1; ++dz) {
            auto it = kept_in_cell.find(Cell{c[0] + dx, c[1] + dy, c[2] + dz});
            if (it == kept_in_cell.end()) continue;
            for (int k : it->second) {
              const double d2 = (kept[k] - p).squaredNorm();
              if (d2 <= best && (found < 0 || k < found || d2 < best)) {
                best = d2;
                found = k;
              }
            }
          }
        }
      }
      if (found < 0) {
        found = static_cast<int>(kept.size());
        kept.push_back(p);
        kept_in_cell[c].push_back(found);
      } else if (kept[found] == p) {
        ++r.merged_exact;
      } else {
        ++r.welded;
      }
    } else {
      auto [it, inserted] = exact.emplace(std::make_tuple(p.x(), p.y(), p.z()),
                                          static_cast<int>(kept.size()));
      if (inserted) {
        kept.push_back(p);
      } else {
        ++r.merged_exact;
      }
      found = it->second;
    }
    remap[v] = found;
  }
  std::vector<Eigen::Vector3i> faces;
  for (int t = 0; t < mesh.triangles.cols(); ++t) {
    const Eigen::Vector3i f(remap[mesh.triangles(0, t)], remap[mesh.triangles(1, t)],
                            remap[mesh.triangles(2, t)]);
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) {
      ++r.dropped_triangles;
      continue;
    }
    faces.push_back(f);
  }
  TriangleMesh out;
  out.vertices.resize(3, static_cast<int>(kept.size()));
  for (size_t i = 0; i < kept.size(); ++i) out.vertices.col(i) = kept[i];
  out.triangles.resize(3, static_cast<int>(faces.size()));
  for (size_t i = 0; i < faces.size(); ++i) out.triangles.col(i) = faces[i];
  return out;
}

std::string DescribeClosednessDefect(const TriangleMesh& mesh) {
  // Directed edge (a, b) -> count; a closed oriented manifold uses each directed
  // edge once and its reverse once.
  std::map<std::pair<int, int>, int> directed;
  for (int t = 0; t < mesh.triangles.cols(); ++t) {
    for (int k = 0; k < 3; ++k) {
      ++directed[{mesh.triangles(k, t), mesh.triangles((k + 1) % 3, t)}];
    }
  }
  for (const auto& [edge, count] : directed) {
    std::ostringstream where;
    where << "edge (" << edge.first << ", " << edge.second << ")";
    if (count > 1) {
      return "non-manifold or inconsistently oriented surface: " + where.str() +
             " is traversed " + std::to_string(count) + " times in one direction";
    }
    const auto reverse = directed.find({edge.second, edge.first});
    if (reverse == directed.end()) {
      return "open surface (not closed): " + where.str() + " belongs to one triangle only";
    }
  }
  return "";
}

MassProperties ComputeMassProperties(const TriangleMesh& mesh) {
  MassProperties props;
  double six_volume = 0.0;
  Vector3d weighted = Vector3d::Zero();
  // Tetrahedra from a reference point inside the bounding box reduce round-off.
  const Vector3d ref = 0.5 * (mesh.vertices.rowwise().minCoeff() +
                              mesh.vertices.rowwise().maxCoeff());
  for (int t = 0; t < mesh.triangles.cols(); ++t) {
    const Vector3d a = mesh.vertices.col(mesh.triangles(0, t)) - ref;
    const Vector3d b = mesh.vertices.col(mesh.triangles(1, t)) - ref;
    const Vector3d c = mesh.vertices.col(mesh.triangles(2, t)) - ref;
    const double v6 = a.dot(b.cross(c));
    six_volume += v6;
    weighted += v6 * (a + b + c) / 4.0;
  }
  props.volume = six_volume / 6.0;
  props.centroid = six_volume != 0.0 ? Vector3d(weighted / six_volume + ref) : ref;
  return props;
}

void FlipTriangles(TriangleMesh* mesh) {
  mesh->triangles.row(1).swap(mesh->triangles.row(2));
}

TriangleMesh TransformMesh(const TriangleMesh& mesh, const Eigen::Isometry3d& X,
                           const Eigen::Vector3d& scale) {
  TriangleMesh out = mesh;
  for (int v = 0; v < out.vertices.cols(); ++v) {
    out.vertices.col(v) = X * Vector3d(mesh.vertices.col(v).cwiseProduct(scale));
  }
  return out;
}

// ---------------------------------------------------------------------------
// Closest point queries.

struct MeshDistanceField::Impl {
  struct Node {
    Eigen::Vector3d lo, hi;
    int left = -1, right = -1;  // children; -1 for a leaf
    int begin = 0, end = 0;     // triangle range in order for a leaf
  };
  std::vector<Vector3d> a, b, c;            // triangle corners
  std::vector<Vector3d> face_normal;        // outward unit normals
  std::vector<std::array<Vector3d, 3>> edge_normal;    // edge k = (corner k, k+1)
  std::vector<std::array<Vector3d, 3>> vertex_normal;  // at corner k
  std::vector<int> order;
  std::vector<Node> nodes;

  int Build(int begin, int end, const std::vector<Vector3d>& centers) {
    Node node;
    node.lo = Vector3d::Constant(std::numeric_limits<double>::infinity());
    node.hi = -node.lo;
    for (int i = begin; i < end; ++i) {
      const int t = order[i];
      for (const Vector3d* p : {&a[t], &b[t], &c[t]}) {
        node.lo = node.lo.cwiseMin(*p);
        node.hi = node.hi.cwiseMax(*p);
      }
    }
    const int id = static_cast<int>(nodes.size());
    nodes.push_back(node);
    if (end - begin <= 4) {
      nodes[id].begin = begin;
      nodes[id].end = end;
      return id;
    }
    Eigen::Index axis;
    (node.hi - node.lo).maxCoeff(&axis);
    const int mid = (begin + end) / 2;
    std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                     [&](int x, int y) { return centers[x][axis] < centers[y][axis]; });
    const int left = Build(begin, mid, centers);
    const int right = Build(mid, end, centers);
    nodes[id].left = left;
    nodes[id].right = right;
    return id;
  }

  static double BoxDistanceSq(const Node& n, const Vector3d& p) {
    const Vector3d d = (n.lo - p).cwiseMax(p - n.hi).cwiseMax(0.0);
    return d.squaredNorm();
  }

  // Closest point on triangle t (Ericson, Real-Time Collision Detection 5.1.5);
  // *feature: 0..2 vertex k, 3..5 edge k-3, 6 face.
  Vector3d ClosestOnTriangle(int t, const Vector3d& p, int* feature) const {
    const Vector3d& A = a[t];
    const Vector3d& B = b[t];
    const Vector3d& C = c[t];
    const Vector3d ab = B - A, ac = C - A, ap = p - A;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) { *feature = 0; return A; }
    const Vector3d bp = p - B;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) { *feature = 1; return B; }
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
      *feature = 3;
      return A + d1 / (d1 - d3) * ab;
    }
    const Vector3d cp = p - C;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) { *feature = 2; return C; }
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
      *feature = 5;
      return A + d2 / (d2 - d6) * ac;
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
      *feature = 4;
      return B + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (C - B);
    }
    *feature = 6;
    const double denom = 1.0 / (va + vb + vc);
    return A + ab * (vb * denom) + ac * (vc * denom);
  }

  const Vector3d& FeatureNormal(int t, int feature) const {
    if (feature < 3) return vertex_normal[t][feature];
    if (feature < 6) return edge_normal[t][feature - 3];
    return face_normal[t];
  }

  bool Query(const Vector3d& p, double max_distance, SurfacePoint* out) const {
    double best_sq = max_distance * max_distance;
    int best_t = -1, best_feature = 6;
    Vector3d best_point = Vector3d::Zero();
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes[stack[--top]];
      if (BoxDistanceSq(n, p) > best_sq) continue;
      if (n.left < 0) {
        for (int i = n.begin; i < n.end; ++i) {
          int feature;
          const Vector3d q = ClosestOnTriangle(order[i], p, &feature);
          const double d_sq = (q - p).squaredNorm();
          if (d_sq <= best_sq) {
            best_sq = d_sq;
            best_t = order[i];
            best_feature = feature;
            best_point = q;
          }
        }
        continue;
      }
      const double dl = BoxDistanceSq(nodes[n.left], p);
      const double dr = BoxDistanceSq(nodes[n.right], p);
      // Push the farther child first so the nearer one is visited first.
      if (dl < dr) {
        stack[top++] = n.right;
        stack[top++] = n.left;
      } else {
        stack[top++] = n.left;
        stack[top++] = n.right;
      }
    }
    if (best_t < 0) return false;
    const Vector3d& outward = FeatureNormal(best_t, best_feature);
    const double distance = std::sqrt(best_sq);
    const bool outside = (p - best_point).dot(outward) >= 0.0;
    out->position = best_point;
    out->triangle = best_t;
    out->signed_distance = outside ? distance : -distance;
    // The inward normal: along the separating direction when clearly off the
    // surface (exact at edges and corners), else the feature's pseudo-normal.
    if (distance > 1e-9) {
      const Vector3d dir = (best_point - p) / distance;
      out->normal = outside ? dir : Vector3d(-dir);
    } else {
      out->normal = -outward;
    }
    if (distance > 1e-9 && best_feature == 6) out->normal = -face_normal[best_t];
    return true;
  }
};

MeshDistanceField::MeshDistanceField(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  const int n_tri = static_cast<int>(mesh.triangles.cols());
  const int n_vert = static_cast<int>(mesh.vertices.cols());
  std::vector<Vector3d> vertex_sum(n_vert, Vector3d::Zero());
  std::map<std::pair<int, int>, Vector3d> edge_sum;
  std::vector<Vector3d> centers(n_tri);
  m.a.resize(n_tri);
  m.b.resize(n_tri);
  m.c.resize(n_tri);
  m.face_normal.resize(n_tri);
  for (int t = 0; t < n_tri; ++t) {
    const int i[3] = {mesh.triangles(0, t), mesh.triangles(1, t), mesh.triangles(2, t)};
    const Vector3d p[3] = {mesh.vertices.col(i[0]), mesh.vertices.col(i[1]),
                           mesh.vertices.col(i[2])};
    m.a[t] = p[0];
    m.b[t] = p[1];
    m.c[t] = p[2];
    centers[t] = (p[0] + p[1] + p[2]) / 3.0;
    Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]);
    n = n.norm() > 0 ? Vector3d(n.normalized()) : Vector3d::UnitZ();
    m.face_normal[t] = n;
    for (int k = 0; k < 3; ++k) {
      const Vector3d e1 = (p[(k + 1) % 3] - p[k]).normalized();
      const Vector3d e2 = (p[(k + 2) % 3] - p[k]).normalized();
      const double angle = std::acos(std::clamp(e1.dot(e2), -1.0, 1.0));
      vertex_sum[i[k]] += angle * n;
      const auto key = std::minmax(i[k], i[(k + 1) % 3]);
      // (Eigen vectors are not zeroed by value-initialisation: insert Zero explicitly.)
      edge_sum.try_emplace({key.first, key.second}, Vector3d::Zero()).first->second += n;
    }
  }
  m.edge_normal.resize(n_tri);
  m.vertex_normal.resize(n_tri);
  auto unit = [](const Vector3d& v, const Vector3d& fallback) {
    return v.norm() > 1e-12 ? Vector3d(v.normalized()) : fallback;
  };
  for (int t = 0; t < n_tri; ++t) {
    for (int k = 0; k < 3; ++k) {
      const int v0 = mesh.triangles(k, t), v1 = mesh.triangles((k + 1) % 3, t);
      const auto key = std::minmax(v0, v1);
      m.edge_normal[t][k] = unit(edge_sum[{key.first, key.second}], m.face_normal[t]);
      m.vertex_normal[t][k] = unit(vertex_sum[v0], m.face_normal[t]);
    }
  }
  m.order.resize(n_tri);
  std::iota(m.order.begin(), m.order.end(), 0);
  if (n_tri > 0) m.Build(0, n_tri, centers);
}

MeshDistanceField::~MeshDistanceField() = default;

SurfacePoint MeshDistanceField::Closest(const Eigen::Vector3d& query) const {
  SurfacePoint result;
  impl_->Query(query, std::numeric_limits<double>::infinity(), &result);
  return result;
}

bool MeshDistanceField::ClosestWithin(const Eigen::Vector3d& query, double max_distance,
                                      SurfacePoint* result) const {
  return impl_->Query(query, max_distance, result);
}

}  // namespace cograsp
