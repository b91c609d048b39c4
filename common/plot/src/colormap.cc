#include <algorithm>
#include <cmath>

#include "cograsp/plot/plot.h"

namespace cograsp {

Rgb ColormapViridis(double t) {
  // Viridis sampled at t = k / 8, k = 0..8; linear interpolation in between.
  static constexpr Rgb kTable[] = {{68, 1, 84},    {71, 45, 123},  {59, 82, 139},
                                   {44, 114, 142}, {33, 144, 140}, {39, 173, 129},
                                   {93, 200, 99},  {170, 220, 50}, {253, 231, 37}};
  constexpr int kLast = sizeof(kTable) / sizeof(kTable[0]) - 1;
  if (!(t > 0.0)) return kTable[0];  // also maps NaN to the low end
  if (t >= 1.0) return kTable[kLast];
  const double position = t * kLast;
  const int k = std::min(kLast - 1, static_cast<int>(std::floor(position)));
  const double f = position - k;
  auto mix = [f](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + (b - a) * f));
  };
  const Rgb& lo = kTable[k];
  const Rgb& hi = kTable[k + 1];
  return Rgb{mix(lo.r, hi.r), mix(lo.g, hi.g), mix(lo.b, hi.b)};
}

}  // namespace cograsp
