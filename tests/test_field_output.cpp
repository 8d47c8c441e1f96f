#include "field_output.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <unistd.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRectilinearGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLRectilinearGridReader.h>

using namespace wap;
namespace fs = std::filesystem;

TEST(FieldOutput, VtkReadsBackEveryArray) {
  FieldSnapshot s;
  s.t = 1.25;
  s.x = {0.0, 0.1, 0.25, 0.5};
  s.y = {-1.0, 0.0, 2.0};
  for (int k = 0; k < 12; ++k)
    s.vorticity.push_back(0.5f * k - 2.0f);
  for (int k = 0; k < 6; ++k) {
    s.u.push_back(1.0f + k);
    s.v.push_back(-0.25f * k);
    s.p.push_back(0.125f * k * k);
    s.mask.push_back(k == 2 ? 1.0f : 0.0f);
  }
  s.outline = {{0, 0}, {1, 0}, {0.5, 0.3}};
  s.h = 0.7;
  s.theta = -0.1;
  s.CT = 0.42;
  const fs::path dir = fs::temp_directory_path() / ("wap_fields_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  write_snapshot(dir, 3, s);
  vtkNew<vtkXMLRectilinearGridReader> r;
  r->SetFileName((dir / "fields" / "000003.vtr").c_str());
  r->Update();
  vtkRectilinearGrid* g = r->GetOutput();
  int dims[3];
  g->GetDimensions(dims);
  EXPECT_EQ(dims[0], 4);
  EXPECT_EQ(dims[1], 3);
  for (int i = 0; i < 4; ++i)
    EXPECT_DOUBLE_EQ(g->GetXCoordinates()->GetTuple1(i), s.x[i]);
  for (int j = 0; j < 3; ++j)
    EXPECT_DOUBLE_EQ(g->GetYCoordinates()->GetTuple1(j), s.y[j]);
  vtkDataArray* w = g->GetPointData()->GetArray("vorticity");
  ASSERT_NE(w, nullptr);
  for (int k = 0; k < 12; ++k)
    EXPECT_FLOAT_EQ(static_cast<float>(w->GetTuple1(k)), s.vorticity[k]);
  const char* names[] = {"u", "v", "p", "body_mask"};
  const std::vector<float>* data[] = {&s.u, &s.v, &s.p, &s.mask};
  for (int a = 0; a < 4; ++a) {
    vtkDataArray* c = g->GetCellData()->GetArray(names[a]);
    ASSERT_NE(c, nullptr) << names[a];
    ASSERT_EQ(c->GetNumberOfTuples(), 6);
    for (int k = 0; k < 6; ++k)
      EXPECT_FLOAT_EQ(static_cast<float>(c->GetTuple1(k)), (*data[a])[k]) << names[a];
  }
  EXPECT_DOUBLE_EQ(g->GetFieldData()->GetArray("TimeValue")->GetTuple1(0), 1.25);
  vtkNew<vtkXMLPolyDataReader> b;
  b->SetFileName((dir / "body" / "000003.vtp").c_str());
  b->Update();
  EXPECT_EQ(b->GetOutput()->GetNumberOfPoints(), 3);
  EXPECT_EQ(b->GetOutput()->GetNumberOfPolys(), 1);
  EXPECT_DOUBLE_EQ(b->GetOutput()->GetFieldData()->GetArray("CT")->GetTuple1(0), 0.42);
  write_pvd(dir / "fields.pvd", {{0.5, "fields/000000.vtr"}, {1.25, "fields/000003.vtr"}});
  const auto e = read_pvd(dir / "fields.pvd");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_DOUBLE_EQ(e[1].first, 1.25);
  EXPECT_EQ(e[1].second, "fields/000003.vtr");
  fs::remove_all(dir);
}
