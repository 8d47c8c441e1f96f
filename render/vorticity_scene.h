#pragma once
// The vorticity scene: omega_z on the stretched grid with a diverging colormap and a
// symmetric range, the foil filled, a colorbar, labels; rendered off-screen to PNG.
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace wap::render {

struct PixelView;

// One instant of the flow, as the renderer needs it (no solver types).
struct VorticityFrame {
  std::vector<double> x, y;                   // grid point coordinates, increasing (nx + 1, ny + 1)
  std::vector<float> omega;                   // at the points, x fastest
  std::vector<std::array<double, 2>> outline; // body polygon, lab frame (may be empty)
  double t = 0.0;
  std::string title;               // first label line, e.g. the case name
  std::vector<std::string> labels; // further lines: "t = ...", "C_T = ..."
};

struct SceneOptions {
  int width = 1280, height = 720;
  double range = 20.0;                              // colormap [-range, range]
  std::array<double, 4> view{-1.0, 4.0, -1.6, 1.6}; // x0, x1, y0, y1 shown
  // none: the view box as given; heave: its y centred on the body (the paper's frames
  // follow the heaving foil); both: x and y centred on the body.
  enum class Follow { none, heave, both } follow = Follow::none;
  bool colorbar = true;
};

// RGB pixels, rows from the top.
struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  std::array<unsigned char, 3> at(int x, int y) const {
    const std::size_t k = 3 * (static_cast<std::size_t>(y) * width + x);
    return {rgb[k], rgb[k + 1], rgb[k + 2]};
  }
};

// The colour of value v in the scene's colormap (for tests and legends).
std::array<unsigned char, 3> colormap(double v, double range);

class VorticityRenderer {
public:
  explicit VorticityRenderer(SceneOptions options);
  ~VorticityRenderer();
  VorticityRenderer(const VorticityRenderer&) = delete;
  VorticityRenderer& operator=(const VorticityRenderer&) = delete;

  Image render(const VorticityFrame& frame);
  const SceneOptions& options() const { return options_; }

private:
  struct Impl;
  // Where the frame's pixels lie in lab coordinates (the view box, following the body).
  PixelView pixel_view(const VorticityFrame& frame) const;
  SceneOptions options_;
  std::unique_ptr<Impl> impl_;
};

void write_png(const Image& image, const std::string& path);
// Renders the context's window and reads its pixels back (rows from the top).
class OffscreenContext;
Image grab(OffscreenContext& context);
// Images side by side in `columns` columns (all the same size).
Image tile(const std::vector<Image>& images, int columns);

} // namespace wap::render
