#pragma once
// CPU rasterisation of the vorticity field and the foil straight into screen pixels.
// Drawing a 262k-cell grid as 524k triangles in software OpenGL (llvmpipe) took 0.25 s a
// frame; sampling the field once per pixel takes a few ms, so the scene hands OpenGL one
// screen-sized picture and only draws the colour bar and labels itself.
#include <array>
#include <cstdint>
#include <vector>

namespace wap::render {

// Pixel (c, r), r counted from the top, covers the square of side `pixel` whose centre is
// (x0 + (c + 0.5) pixel, y1 - (r + 0.5) pixel) in lab coordinates.
struct PixelView {
  int width = 0, height = 0;
  double x0 = 0.0, y1 = 0.0, pixel = 1.0;
};

using Rgb = std::array<std::uint8_t, 3>;

// A colormap sampled at `table.size()` evenly spaced values over [-range, range]; values
// outside are clamped to the ends.
struct ColorTable {
  std::vector<Rgb> table;
  double range = 1.0;
  const Rgb& operator()(double v) const;
};

// Writes into rgb (width * height * 3, rows from the top) the bilinear interpolant of the
// point values `omega` ((x.size() * y.size()), x fastest) on the rectilinear grid x, y,
// coloured by `colors`; pixels outside the grid get `background`.
void raster_field(const std::vector<double>& x, const std::vector<double>& y,
                  const std::vector<float>& omega, const ColorTable& colors, const PixelView& view,
                  Rgb background, std::vector<std::uint8_t>& rgb);

// Fills a closed polygon (lab coordinates) over rgb with `fill` and a rim of `edge` colour
// `edge_px` pixels wide inside its boundary, anti-aliased: each pixel is blended by the
// area the polygon covers in it (exact across a row, 4 sub-rows down).
void raster_polygon(const std::vector<std::array<double, 2>>& outline, const PixelView& view,
                    Rgb fill, Rgb edge, double edge_px, std::vector<std::uint8_t>& rgb);

// Fraction of each pixel covered by the polygon, over the rows [r0, r1) and all columns
// (row-major, (r1 - r0) * width values). Exposed for tests.
std::vector<float> polygon_coverage(const std::vector<std::array<double, 2>>& outline,
                                    const PixelView& view, int r0, int r1);

} // namespace wap::render

namespace wap::render {

// A picture with coverage laid over the frame: premultiplied colour (rgb already scaled by
// alpha) and alpha per pixel, rows from the top; (left, top) is its place in the frame.
struct Overlay {
  int left = 0, top = 0, width = 0, height = 0;
  std::vector<std::uint8_t> rgb, alpha;
};

// dst = overlay + (1 - alpha) dst, clipped to the frame (frame_width x frame_height).
void composite(const Overlay& overlay, int frame_width, int frame_height,
               std::vector<std::uint8_t>& rgb);

} // namespace wap::render
