// Points evenly spaced by arc length along a polyline, in 2D (cap outlines) or 3D (graph lines):
// the one resampler behind every block edge's nodes.
#pragma once
#include <algorithm>
#include <vector>

namespace hb {

// count+1 points along p, evenly spaced by arc length, ends exact.
template <class P>
std::vector<P> by_arc_length(const std::vector<P> &p, int count) {
  std::vector<double> s(p.size(), 0.0);
  for (size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + (p[i] - p[i - 1]).norm();
  std::vector<P> out{p.front()};
  size_t j = 0;
  for (int k = 1; k < count; ++k) {
    const double target = s.back() * k / count;
    while (j + 2 < p.size() && s[j + 1] < target) ++j;
    const double seg = s[j + 1] - s[j];
    const double a = seg > 0 ? std::clamp((target - s[j]) / seg, 0.0, 1.0) : 0.0;
    out.push_back((1 - a) * p[j] + a * p[j + 1]);
  }
  out.push_back(p.back());
  return out;
}

}  // namespace hb
