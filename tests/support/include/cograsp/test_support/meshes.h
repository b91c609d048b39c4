#pragma once
/// @file Closed test meshes as OBJ text, for objects the planners were not tuned on.

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace cograsp::test {

namespace internal {

inline std::string ObjText(const std::vector<std::vector<double>>& v,
                           const std::vector<std::vector<int>>& f) {
  std::string out;
  char line[128];
  for (const std::vector<double>& p : v) {
    std::snprintf(line, sizeof line, "v %.12f %.12f %.12f\n", p[0], p[1], p[2]);
    out += line;
  }
  for (const std::vector<int>& t : f) {
    std::snprintf(line, sizeof line, "f %d %d %d\n", t[0] + 1, t[1] + 1, t[2] + 1);
    out += line;
  }
  return out;
}

}  // namespace internal

/// A closed cylinder along z, centred at the origin, as a prism of @p sides facets
/// (outward-facing triangles), in metres.
inline std::string CylinderObj(double radius, double length, int sides = 48) {
  std::vector<std::vector<double>> v;
  std::vector<std::vector<int>> f;
  for (int k = 0; k < sides; ++k) {
    const double a = 2.0 * M_PI * k / sides;
    v.push_back({radius * std::cos(a), radius * std::sin(a), -0.5 * length});
    v.push_back({radius * std::cos(a), radius * std::sin(a), 0.5 * length});
  }
  const int bottom = 2 * sides, top = 2 * sides + 1;
  v.push_back({0.0, 0.0, -0.5 * length});
  v.push_back({0.0, 0.0, 0.5 * length});
  for (int k = 0; k < sides; ++k) {
    const int i0 = 2 * k, i1 = 2 * k + 1, j0 = 2 * ((k + 1) % sides), j1 = j0 + 1;
    f.push_back({i0, j0, j1});
    f.push_back({i0, j1, i1});
    f.push_back({bottom, j0, i0});
    f.push_back({top, i1, j1});
  }
  return internal::ObjText(v, f);
}

/// A closed ellipsoid with semi-axes @p a, @p b, @p c along x, y, z (UV sphere of
/// @p rings latitude bands and @p segments longitudes, scaled), in metres.
inline std::string EllipsoidObj(double a, double b, double c, int rings = 16,
                                int segments = 32) {
  std::vector<std::vector<double>> v;
  std::vector<std::vector<int>> f;
  v.push_back({0.0, 0.0, c});  // north pole
  for (int r = 1; r < rings; ++r) {
    const double th = M_PI * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double ph = 2.0 * M_PI * s / segments;
      v.push_back({a * std::sin(th) * std::cos(ph), b * std::sin(th) * std::sin(ph),
                   c * std::cos(th)});
    }
  }
  const int south = static_cast<int>(v.size());
  v.push_back({0.0, 0.0, -c});
  auto at = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) f.push_back({0, at(1, s), at(1, s + 1)});
  for (int r = 1; r + 1 < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      f.push_back({at(r, s), at(r + 1, s), at(r + 1, s + 1)});
      f.push_back({at(r, s), at(r + 1, s + 1), at(r, s + 1)});
    }
  }
  for (int s = 0; s < segments; ++s) f.push_back({south, at(rings - 1, s + 1), at(rings - 1, s)});
  return internal::ObjText(v, f);
}

}  // namespace cograsp::test
