#include "field_reader.h"

#include "pvd.h"

#include <fstream>
#include <stdexcept>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRectilinearGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLRectilinearGridReader.h>

namespace wap::render {

namespace fs = std::filesystem;

namespace {

double field_value(vtkFieldData* fd, const char* name) {
  if (!fd)
    return 0.0;
  vtkDataArray* a = fd->GetArray(name);
  return a && a->GetNumberOfTuples() > 0 ? a->GetTuple1(0) : 0.0;
}
} // namespace

std::vector<FieldEntry> list_fields(const fs::path& run) {
  const auto fields = read_pvd(run / "fields.pvd");
  if (fields.empty())
    throw std::runtime_error(
        run.string() + " has no fields (fields.pvd): run the case with "
                       "simulation.fields_every > 0, or render while running (wap run --render)");
  const auto bodies = read_pvd(run / "body.pvd");
  std::vector<FieldEntry> out;
  for (std::size_t k = 0; k < fields.size(); ++k) {
    FieldEntry e;
    e.t = fields[k].first;
    e.field = run / fields[k].second;
    if (k < bodies.size())
      e.body = run / bodies[k].second;
    out.push_back(e);
  }
  return out;
}

LoadedFrame load_frame(const FieldEntry& e) {
  vtkNew<vtkXMLRectilinearGridReader> r;
  r->SetFileName(e.field.c_str());
  r->Update();
  vtkRectilinearGrid* g = r->GetOutput();
  if (!g || g->GetNumberOfPoints() == 0)
    throw std::runtime_error("cannot read " + e.field.string());
  LoadedFrame out;
  VorticityFrame& f = out.frame;
  f.t = e.t;
  for (vtkIdType i = 0; i < g->GetXCoordinates()->GetNumberOfTuples(); ++i)
    f.x.push_back(g->GetXCoordinates()->GetTuple1(i));
  for (vtkIdType j = 0; j < g->GetYCoordinates()->GetNumberOfTuples(); ++j)
    f.y.push_back(g->GetYCoordinates()->GetTuple1(j));
  vtkDataArray* w = g->GetPointData()->GetArray("vorticity");
  if (!w)
    throw std::runtime_error(e.field.string() + " has no vorticity array");
  f.omega.resize(static_cast<std::size_t>(w->GetNumberOfTuples()));
  for (vtkIdType k = 0; k < w->GetNumberOfTuples(); ++k)
    f.omega[static_cast<std::size_t>(k)] = static_cast<float>(w->GetTuple1(k));
  if (!e.body.empty() && fs::exists(e.body)) {
    vtkNew<vtkXMLPolyDataReader> b;
    b->SetFileName(e.body.c_str());
    b->Update();
    vtkPolyData* p = b->GetOutput();
    for (vtkIdType k = 0; k < p->GetNumberOfPoints(); ++k) {
      double q[3];
      p->GetPoint(k, q);
      f.outline.push_back({q[0], q[1]});
    }
    out.h = field_value(p->GetFieldData(), "h");
    out.theta = field_value(p->GetFieldData(), "theta");
    out.CT = field_value(p->GetFieldData(), "CT");
  }
  return out;
}

} // namespace wap::render
