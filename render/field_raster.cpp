#include "field_raster.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wap::render {

const Rgb& ColorTable::operator()(double v) const {
  const double n = static_cast<double>(table.size() - 1);
  const double s = std::clamp((v + range) / (2.0 * range), 0.0, 1.0);
  return table[static_cast<std::size_t>(std::lround(s * n))];
}

namespace {
// For each pixel centre along one axis: the grid interval holding it and the weight of its
// upper end, or index -1 when the centre is outside the grid.
struct Stencil {
  std::vector<int> index;
  std::vector<float> weight;
};

Stencil stencil(const std::vector<double>& g, int n, double first, double step) {
  Stencil s;
  s.index.assign(n, -1);
  s.weight.assign(n, 0.0f);
  for (int k = 0; k < n; ++k) {
    const double p = first + step * k;
    if (!(p >= g.front() && p <= g.back()))
      continue;
    const auto it = std::upper_bound(g.begin(), g.end(), p);
    const int i = std::clamp(static_cast<int>(it - g.begin()) - 1, 0, static_cast<int>(g.size()) - 2);
    s.index[k] = i;
    s.weight[k] = static_cast<float>((p - g[i]) / (g[i + 1] - g[i]));
  }
  return s;
}
} // namespace

void raster_field(const std::vector<double>& x, const std::vector<double>& y,
                  const std::vector<float>& omega, const ColorTable& colors, const PixelView& v,
                  Rgb background, std::vector<std::uint8_t>& rgb) {
  const std::size_t nx = x.size();
  if (nx < 2 || y.size() < 2 || omega.size() != nx * y.size() || colors.table.empty())
    throw std::invalid_argument("raster_field: field does not match its grid");
  rgb.resize(static_cast<std::size_t>(v.width) * v.height * 3);
  const Stencil cols = stencil(x, v.width, v.x0 + 0.5 * v.pixel, v.pixel);
  const Stencil rows = stencil(y, v.height, v.y1 - 0.5 * v.pixel, -v.pixel);
  for (int r = 0; r < v.height; ++r) {
    std::uint8_t* out = rgb.data() + static_cast<std::size_t>(r) * v.width * 3;
    const int j = rows.index[r];
    if (j < 0) {
      for (int c = 0; c < v.width; ++c)
        std::copy(background.begin(), background.end(), out + 3 * c);
      continue;
    }
    const float wy = rows.weight[r];
    const float* lo = omega.data() + static_cast<std::size_t>(j) * nx;
    const float* hi = lo + nx;
    for (int c = 0; c < v.width; ++c) {
      const int i = cols.index[c];
      if (i < 0) {
        std::copy(background.begin(), background.end(), out + 3 * c);
        continue;
      }
      const float wx = cols.weight[c];
      const float a = lo[i] + wx * (lo[i + 1] - lo[i]);
      const float b = hi[i] + wx * (hi[i + 1] - hi[i]);
      const Rgb& col = colors(a + wy * (b - a));
      std::copy(col.begin(), col.end(), out + 3 * c);
    }
  }
}

std::vector<float> polygon_coverage(const std::vector<std::array<double, 2>>& poly,
                                    const PixelView& v, int r0, int r1) {
  constexpr int sub_rows = 4;
  std::vector<float> cov(static_cast<std::size_t>(std::max(0, r1 - r0)) * v.width, 0.0f);
  std::vector<double> crossings;
  const std::size_t n = poly.size();
  for (int r = r0; r < r1; ++r)
    for (int s = 0; s < sub_rows; ++s) {
      const double ys = v.y1 - (r + (s + 0.5) / sub_rows) * v.pixel;
      crossings.clear();
      for (std::size_t k = 0; k < n; ++k) {
        const auto& a = poly[k];
        const auto& b = poly[(k + 1) % n];
        // Half-open in y so that a vertex on the line is counted once.
        if ((a[1] <= ys) != (b[1] <= ys))
          crossings.push_back(a[0] + (ys - a[1]) / (b[1] - a[1]) * (b[0] - a[0]));
      }
      std::sort(crossings.begin(), crossings.end());
      float* row = cov.data() + static_cast<std::size_t>(r - r0) * v.width;
      for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
        // The span in pixel units; each pixel gets the length of its overlap.
        const double ua = std::max(0.0, (crossings[k] - v.x0) / v.pixel);
        const double ub = std::min(static_cast<double>(v.width), (crossings[k + 1] - v.x0) / v.pixel);
        for (int c = static_cast<int>(ua); c < ub && c < v.width; ++c) {
          const double overlap = std::min(ub, c + 1.0) - std::max(ua, static_cast<double>(c));
          row[c] += static_cast<float>(overlap / sub_rows);
        }
      }
    }
  return cov;
}

namespace {
// The polygon moved `d` inwards along its vertex normals (smooth outlines such as the
// foil's; a sharp corner moves by d / cos of its half angle, which a thin rim tolerates).
std::vector<std::array<double, 2>> shrink(const std::vector<std::array<double, 2>>& p, double d) {
  const std::size_t n = p.size();
  double area2 = 0.0;
  for (std::size_t k = 0; k < n; ++k)
    area2 += p[k][0] * p[(k + 1) % n][1] - p[(k + 1) % n][0] * p[k][1];
  const double inward = area2 > 0 ? 1.0 : -1.0; // counter-clockwise: the left is inside
  std::vector<std::array<double, 2>> q(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto& a = p[(k + n - 1) % n];
    const auto& b = p[(k + 1) % n];
    double tx = b[0] - a[0], ty = b[1] - a[1];
    const double len = std::hypot(tx, ty);
    if (len == 0.0) {
      q[k] = p[k];
      continue;
    }
    tx /= len;
    ty /= len;
    q[k] = {p[k][0] - inward * ty * d, p[k][1] + inward * tx * d};
  }
  return q;
}
} // namespace

void raster_polygon(const std::vector<std::array<double, 2>>& outline, const PixelView& v,
                    Rgb fill, Rgb edge, double edge_px, std::vector<std::uint8_t>& rgb) {
  if (outline.size() < 3)
    return;
  double ylo = outline[0][1], yhi = ylo;
  for (const auto& p : outline) {
    ylo = std::min(ylo, p[1]);
    yhi = std::max(yhi, p[1]);
  }
  const int r0 = std::clamp(static_cast<int>(std::floor((v.y1 - yhi) / v.pixel)), 0, v.height);
  const int r1 = std::clamp(static_cast<int>(std::ceil((v.y1 - ylo) / v.pixel)) + 1, 0, v.height);
  if (r0 >= r1)
    return;
  const auto outer = polygon_coverage(outline, v, r0, r1);
  const auto inner = polygon_coverage(shrink(outline, edge_px * v.pixel), v, r0, r1);
  for (int r = r0; r < r1; ++r)
    for (int c = 0; c < v.width; ++c) {
      const std::size_t k = static_cast<std::size_t>(r - r0) * v.width + c;
      const float co = std::min(1.0f, outer[k]);
      if (co <= 0.0f)
        continue;
      const float ci = std::clamp(inner[k], 0.0f, co);
      std::uint8_t* px = rgb.data() + (static_cast<std::size_t>(r) * v.width + c) * 3;
      for (int ch = 0; ch < 3; ++ch)
        px[ch] = static_cast<std::uint8_t>(
            std::lround((1.0f - co) * px[ch] + (co - ci) * edge[ch] + ci * fill[ch]));
    }
}

} // namespace wap::render

namespace wap::render {

void composite(const Overlay& o, int fw, int fh, std::vector<std::uint8_t>& rgb) {
  for (int r = 0; r < o.height; ++r) {
    const int y = o.top + r;
    if (y < 0 || y >= fh)
      continue;
    for (int c = 0; c < o.width; ++c) {
      const int x = o.left + c;
      const std::size_t k = static_cast<std::size_t>(r) * o.width + c;
      if (x < 0 || x >= fw || o.alpha[k] == 0)
        continue;
      std::uint8_t* px = rgb.data() + (static_cast<std::size_t>(y) * fw + x) * 3;
      const int keep = 255 - o.alpha[k];
      for (int ch = 0; ch < 3; ++ch)
        px[ch] = static_cast<std::uint8_t>(o.rgb[3 * k + ch] + (keep * px[ch] + 127) / 255);
    }
  }
}

} // namespace wap::render
