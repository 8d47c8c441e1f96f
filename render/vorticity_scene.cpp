#include "vorticity_scene.h"

#include "field_raster.h"
#include "offscreen.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vtkColorTransferFunction.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

namespace wap::render {

namespace {
vtkSmartPointer<vtkColorTransferFunction> make_lut(double range) {
  // Moreland's cool-warm diverging map: blue - light grey - red, perceptually balanced.
  auto lut = vtkSmartPointer<vtkColorTransferFunction>::New();
  lut->SetColorSpaceToDiverging();
  lut->AddRGBPoint(-range, 0.230, 0.299, 0.754);
  lut->AddRGBPoint(range, 0.706, 0.016, 0.150);
  lut->ClampingOn();
  return lut;
}
} // namespace

std::array<unsigned char, 3> colormap(double v, double range) {
  const auto lut = make_lut(range);
  double c[3];
  lut->GetColor(std::clamp(v, -range, range), c);
  return {static_cast<unsigned char>(std::lround(255 * c[0])),
          static_cast<unsigned char>(std::lround(255 * c[1])),
          static_cast<unsigned char>(std::lround(255 * c[2]))};
}

struct VorticityRenderer::Impl {
  // The field, the foil and the labels are drawn on the CPU into `pixels` (see
  // field_raster.h); no OpenGL runs per frame. VTK lays out the colour bar (rendered once,
  // off-screen) and draws the labels through FreeType.
  ColorTable colors;
  std::vector<std::uint8_t> pixels;
  Overlay bar;
  vtkNew<vtkTextProperty> text;
};

namespace {
// The colour bar as an overlay: VTK's scalar bar drawn off-screen once on white and once on
// black; where the two differ the bar is partly transparent (alpha = 1 - (white - black)).
Overlay colour_bar(const SceneOptions& o, vtkColorTransferFunction* lut) {
  OffscreenContext context(o.width, o.height);
  vtkNew<vtkRenderer> renderer;
  renderer->UseFXAAOff();
  context.window()->AddRenderer(renderer);
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(lut);
  bar->SetTitle("vorticity  omega_z C/U"); // VTK's built-in font has no Greek
  bar->SetNumberOfLabels(5);
  bar->SetOrientationToHorizontal();
  bar->SetPosition(0.60, 0.03);
  bar->SetWidth(0.36);
  bar->SetHeight(0.13);
  bar->SetLabelFormat("%.0f");
  bar->UnconstrainedFontSizeOn();
  for (vtkTextProperty* p : {bar->GetTitleTextProperty(), bar->GetLabelTextProperty()}) {
    p->SetColor(0, 0, 0);
    p->SetFontSize(std::max(12, o.height / 40));
    p->ItalicOff();
    p->BoldOff();
    p->ShadowOff();
  }
  renderer->AddActor2D(bar);
  renderer->SetBackground(1, 1, 1);
  const Image white = grab(context);
  renderer->SetBackground(0, 0, 0);
  const Image black = grab(context);
  Overlay out;
  int x0 = white.width, x1 = -1, y0 = white.height, y1 = -1;
  std::vector<std::uint8_t> alpha(static_cast<std::size_t>(white.width) * white.height);
  for (std::size_t k = 0; k < alpha.size(); ++k) {
    int diff = 0;
    for (int ch = 0; ch < 3; ++ch)
      diff += white.rgb[3 * k + ch] - black.rgb[3 * k + ch];
    alpha[k] = static_cast<std::uint8_t>(std::clamp(255 - (diff + 1) / 3, 0, 255));
    if (alpha[k] > 0) {
      const int x = static_cast<int>(k % white.width), y = static_cast<int>(k / white.width);
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  if (x1 < x0)
    return out;
  out.left = x0;
  out.top = y0;
  out.width = x1 - x0 + 1;
  out.height = y1 - y0 + 1;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const std::size_t k = static_cast<std::size_t>(y) * white.width + x;
      out.alpha.push_back(alpha[k]);
      for (int ch = 0; ch < 3; ++ch)
        out.rgb.push_back(black.rgb[3 * k + ch]);
    }
  return out;
}

// `text` drawn by FreeType with its top-left corner at pixel (left, top).
Overlay text_overlay(vtkTextProperty* prop, const std::string& text, int left, int top) {
  Overlay out;
  if (text.empty())
    return out;
  vtkNew<vtkImageData> img;
  int dims[2];
  if (!vtkTextRenderer::GetInstance()->RenderString(prop, text, img, dims, 72) ||
      img->GetNumberOfScalarComponents() != 4 || img->GetScalarType() != VTK_UNSIGNED_CHAR)
    return out;
  int ext[6];
  img->GetExtent(ext);
  out.width = ext[1] - ext[0] + 1;
  out.height = ext[3] - ext[2] + 1;
  // The extent's origin is the anchor (top-left justified), and VTK's rows run upwards:
  // extent row ext[3] is the top one.
  out.left = left + ext[0];
  out.top = top - ext[3];
  const auto* src = static_cast<const unsigned char*>(img->GetScalarPointer());
  for (int r = 0; r < out.height; ++r) {
    const unsigned char* row = src + static_cast<std::size_t>(out.height - 1 - r) * out.width * 4;
    for (int c = 0; c < out.width; ++c) {
      const int a = row[4 * c + 3];
      out.alpha.push_back(static_cast<std::uint8_t>(a));
      for (int ch = 0; ch < 3; ++ch)
        out.rgb.push_back(static_cast<std::uint8_t>((row[4 * c + ch] * a + 127) / 255));
    }
  }
  return out;
}
} // namespace

VorticityRenderer::VorticityRenderer(SceneOptions o)
    : options_(o), impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  const auto lut = make_lut(o.range);
  m.colors.range = o.range;
  constexpr int table_size = 1024;
  for (int k = 0; k < table_size; ++k) {
    double c[3];
    lut->GetColor(-o.range + 2.0 * o.range * k / (table_size - 1), c);
    m.colors.table.push_back({static_cast<std::uint8_t>(std::lround(255 * c[0])),
                              static_cast<std::uint8_t>(std::lround(255 * c[1])),
                              static_cast<std::uint8_t>(std::lround(255 * c[2]))});
  }
  if (o.colorbar)
    m.bar = colour_bar(o, lut);
  m.text->SetColor(0, 0, 0);
  m.text->SetFontSize(std::max(12, o.height / 30));
  m.text->SetJustificationToLeft();
  m.text->SetVerticalJustificationToTop();
}

VorticityRenderer::~VorticityRenderer() = default;

PixelView VorticityRenderer::pixel_view(const VorticityFrame& f) const {
  auto [x0, x1, y0, y1] = options_.view;
  if (options_.follow != SceneOptions::Follow::none && !f.outline.empty()) {
    double cx = 0, cy = 0;
    for (const auto& p : f.outline) {
      cx += p[0] / f.outline.size();
      cy += p[1] / f.outline.size();
    }
    const double hx = 0.5 * (x1 - x0), hy = 0.5 * (y1 - y0);
    if (options_.follow == SceneOptions::Follow::both) {
      x0 = cx - hx;
      x1 = cx + hx;
    }
    y0 = cy - hy;
    y1 = cy + hy;
  }
  // The whole box in view, centred, with square pixels.
  const double aspect = static_cast<double>(options_.width) / options_.height;
  const double half_h = std::max(0.5 * (y1 - y0), 0.5 * (x1 - x0) / aspect);
  PixelView v;
  v.width = options_.width;
  v.height = options_.height;
  v.pixel = 2.0 * half_h / options_.height;
  v.x0 = 0.5 * (x0 + x1) - 0.5 * v.pixel * options_.width;
  v.y1 = 0.5 * (y0 + y1) + half_h;
  return v;
}

Image VorticityRenderer::render(const VorticityFrame& f) {
  Impl& m = *impl_;
  const std::size_t nx = f.x.size(), ny = f.y.size();
  if (nx < 2 || ny < 2 || f.omega.size() != nx * ny)
    throw std::runtime_error("render: vorticity array does not match the grid");
  const PixelView v = pixel_view(f);
  raster_field(f.x, f.y, f.omega, m.colors, v, {255, 255, 255}, m.pixels);
  raster_polygon(f.outline, v, {89, 89, 89}, {0, 0, 0}, 1.3, m.pixels);
  composite(m.bar, v.width, v.height, m.pixels);
  std::string label = f.title;
  for (const auto& l : f.labels)
    label += (label.empty() ? "" : "\n") + l;
  composite(text_overlay(m.text, label, static_cast<int>(0.012 * v.width),
                         static_cast<int>(0.025 * v.height)),
            v.width, v.height, m.pixels);
  Image out;
  out.width = v.width;
  out.height = v.height;
  out.rgb = m.pixels;
  return out;
}

Image grab(OffscreenContext& context) {
  context.window()->Render();
  vtkNew<vtkWindowToImageFilter> filter;
  filter->SetInput(context.window());
  filter->SetInputBufferTypeToRGB();
  filter->ReadFrontBufferOff();
  filter->Update();
  vtkImageData* img = filter->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  Image out;
  out.width = dims[0];
  out.height = dims[1];
  out.rgb.resize(static_cast<std::size_t>(dims[0]) * dims[1] * 3);
  auto* src = static_cast<unsigned char*>(img->GetScalarPointer());
  // VTK's rows run from the bottom; ours from the top.
  for (int y = 0; y < dims[1]; ++y)
    std::copy_n(src + static_cast<std::size_t>(dims[1] - 1 - y) * dims[0] * 3, dims[0] * 3,
                out.rgb.data() + static_cast<std::size_t>(y) * dims[0] * 3);
  return out;
}

void write_png(const Image& image, const std::string& path) {
  vtkNew<vtkImageData> img;
  img->SetDimensions(image.width, image.height, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<unsigned char*>(img->GetScalarPointer());
  for (int y = 0; y < image.height; ++y)
    std::copy_n(image.rgb.data() + static_cast<std::size_t>(image.height - 1 - y) * image.width * 3,
                image.width * 3, dst + static_cast<std::size_t>(y) * image.width * 3);
  vtkNew<vtkPNGWriter> w;
  const std::string tmp = path + ".tmp.png";
  w->SetFileName(tmp.c_str());
  w->SetInputData(img);
  w->Write();
  if (w->GetErrorCode() != 0 || std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot write " + path);
}

Image tile(const std::vector<Image>& images, int columns) {
  if (images.empty())
    return {};
  const int w = images[0].width, h = images[0].height;
  const int rows = (static_cast<int>(images.size()) + columns - 1) / columns;
  Image out;
  out.width = w * columns;
  out.height = h * rows;
  out.rgb.assign(static_cast<std::size_t>(out.width) * out.height * 3, 255);
  for (std::size_t k = 0; k < images.size(); ++k) {
    const int ox = static_cast<int>(k) % columns * w, oy = static_cast<int>(k) / columns * h;
    for (int y = 0; y < h; ++y)
      std::copy_n(images[k].rgb.data() + static_cast<std::size_t>(y) * w * 3, w * 3,
                  out.rgb.data() + (static_cast<std::size_t>(oy + y) * out.width + ox) * 3);
  }
  return out;
}

} // namespace wap::render
