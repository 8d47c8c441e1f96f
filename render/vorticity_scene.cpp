#include "vorticity_scene.h"

#include "offscreen.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataSetMapper.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRectilinearGrid.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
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
  OffscreenContext context;
  vtkNew<vtkRenderer> renderer;
  // The field as quads of a polydata built once per grid: later frames only replace the
  // scalars (no surface extraction per frame).
  vtkNew<vtkPolyData> surface;
  vtkNew<vtkFloatArray> omega;
  std::vector<double> cached_x, cached_y;
  vtkNew<vtkPolyDataMapper> field_mapper;
  vtkNew<vtkActor> field_actor;
  vtkNew<vtkPolyData> body;
  vtkNew<vtkPolyDataMapper> body_mapper;
  vtkNew<vtkActor> body_actor, body_edge;
  vtkNew<vtkPolyDataMapper> edge_mapper;
  vtkNew<vtkPolyData> edge;
  vtkNew<vtkScalarBarActor> bar;
  vtkNew<vtkTextActor> text;
  vtkSmartPointer<vtkColorTransferFunction> lut;
  Impl(int w, int h) : context(w, h) {}
};

VorticityRenderer::VorticityRenderer(SceneOptions o)
    : options_(o), impl_(std::make_unique<Impl>(o.width, o.height)) {
  Impl& m = *impl_;
  m.lut = make_lut(o.range);
  m.renderer->SetBackground(1, 1, 1);
  m.renderer->UseFXAAOff();
  m.context.window()->AddRenderer(m.renderer);
  m.omega->SetName("vorticity");
  m.surface->GetPointData()->SetScalars(m.omega);
  m.field_mapper->SetInputData(m.surface);
  m.field_mapper->SetLookupTable(m.lut);
  m.field_mapper->SetScalarRange(-o.range, o.range);
  m.field_mapper->SetScalarModeToUsePointData();
  m.field_mapper->InterpolateScalarsBeforeMappingOn();
  m.field_actor->SetMapper(m.field_mapper);
  m.renderer->AddActor(m.field_actor);
  m.body_mapper->SetInputData(m.body);
  m.body_actor->SetMapper(m.body_mapper);
  m.body_actor->GetProperty()->SetColor(0.35, 0.35, 0.35);
  m.body_actor->GetProperty()->LightingOff();
  m.renderer->AddActor(m.body_actor);
  m.edge_mapper->SetInputData(m.edge);
  m.body_edge->SetMapper(m.edge_mapper);
  m.body_edge->GetProperty()->SetColor(0, 0, 0);
  m.body_edge->GetProperty()->SetLineWidth(1.5);
  m.body_edge->GetProperty()->LightingOff();
  m.renderer->AddActor(m.body_edge);
  m.field_actor->GetProperty()->LightingOff();
  if (o.colorbar) {
    m.bar->SetLookupTable(m.lut);
    m.bar->SetTitle("vorticity  omega_z C/U"); // VTK's built-in font has no Greek
    m.bar->SetNumberOfLabels(5);
    m.bar->SetOrientationToHorizontal();
    m.bar->SetPosition(0.60, 0.03);
    m.bar->SetWidth(0.36);
    m.bar->SetHeight(0.11);
    m.bar->SetLabelFormat("%.0f");
    m.bar->UnconstrainedFontSizeOn();
    for (vtkTextProperty* p : {m.bar->GetTitleTextProperty(), m.bar->GetLabelTextProperty()}) {
      p->SetColor(0, 0, 0);
      p->SetFontSize(std::max(12, o.height / 40));
      p->ItalicOff();
      p->BoldOff();
      p->ShadowOff();
    }
    m.renderer->AddActor2D(m.bar);
  }
  m.text->GetTextProperty()->SetColor(0, 0, 0);
  m.text->GetTextProperty()->SetFontSize(std::max(12, o.height / 30));
  m.text->GetTextProperty()->SetVerticalJustificationToTop();
  m.text->SetPosition(0.012 * o.width, 0.975 * o.height);
  m.renderer->AddActor2D(m.text);
}

VorticityRenderer::~VorticityRenderer() = default;

Image VorticityRenderer::render(const VorticityFrame& f) {
  Impl& m = *impl_;
  const int nx = static_cast<int>(f.x.size()), ny = static_cast<int>(f.y.size());
  if (nx < 2 || ny < 2 || f.omega.size() != static_cast<std::size_t>(nx) * ny)
    throw std::runtime_error("render: vorticity array does not match the grid");
  if (f.x != m.cached_x || f.y != m.cached_y) {
    vtkNew<vtkPoints> gp;
    gp->SetNumberOfPoints(static_cast<vtkIdType>(nx) * ny);
    vtkIdType id = 0;
    for (double y : f.y)
      for (double x : f.x)
        gp->SetPoint(id++, x, y, 0.0);
    vtkNew<vtkCellArray> quads;
    quads->AllocateEstimate(static_cast<vtkIdType>(nx - 1) * (ny - 1), 4);
    for (int j = 0; j + 1 < ny; ++j)
      for (int i = 0; i + 1 < nx; ++i) {
        const vtkIdType a = i + static_cast<vtkIdType>(j) * nx;
        const vtkIdType q[4] = {a, a + 1, a + 1 + nx, a + nx};
        quads->InsertNextCell(4, q);
      }
    m.surface->SetPoints(gp);
    m.surface->SetPolys(quads);
    m.cached_x = f.x;
    m.cached_y = f.y;
  }
  m.omega->SetNumberOfValues(static_cast<vtkIdType>(f.omega.size()));
  std::copy(f.omega.begin(), f.omega.end(), m.omega->GetPointer(0));
  m.omega->Modified();
  m.surface->Modified();

  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> poly, line;
  double cx = 0, cy = 0;
  if (!f.outline.empty()) {
    poly->InsertNextCell(static_cast<int>(f.outline.size()));
    line->InsertNextCell(static_cast<int>(f.outline.size()) + 1);
    for (std::size_t k = 0; k < f.outline.size(); ++k) {
      pts->InsertNextPoint(f.outline[k][0], f.outline[k][1], 0.01);
      poly->InsertCellPoint(static_cast<vtkIdType>(k));
      line->InsertCellPoint(static_cast<vtkIdType>(k));
      cx += f.outline[k][0] / f.outline.size();
      cy += f.outline[k][1] / f.outline.size();
    }
    line->InsertCellPoint(0);
  }
  m.body->SetPoints(pts);
  m.body->SetPolys(poly);
  m.body->Modified();
  m.edge->SetPoints(pts);
  m.edge->SetLines(line);
  m.edge->Modified();

  std::string label = f.title;
  for (const auto& l : f.labels)
    label += (label.empty() ? "" : "\n") + l;
  m.text->SetInput(label.c_str());

  // Parallel projection fitting the view box (centred on the body when following).
  auto [x0, x1, y0, y1] = options_.view;
  if (options_.follow != SceneOptions::Follow::none && !f.outline.empty()) {
    const double hx = 0.5 * (x1 - x0), hy = 0.5 * (y1 - y0);
    if (options_.follow == SceneOptions::Follow::both) {
      x0 = cx - hx;
      x1 = cx + hx;
    }
    y0 = cy - hy;
    y1 = cy + hy;
  }
  vtkCamera* cam = m.renderer->GetActiveCamera();
  cam->ParallelProjectionOn();
  const double mx = 0.5 * (x0 + x1), my = 0.5 * (y0 + y1);
  cam->SetFocalPoint(mx, my, 0);
  cam->SetPosition(mx, my, 10);
  cam->SetViewUp(0, 1, 0);
  const double aspect = static_cast<double>(options_.width) / options_.height;
  cam->SetParallelScale(std::max(0.5 * (y1 - y0), 0.5 * (x1 - x0) / aspect));
  m.renderer->ResetCameraClippingRange();

  return grab(m.context);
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
