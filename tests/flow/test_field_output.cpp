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
  for (int k = 0; k < 12; ++k) {
    s.vorticity.push_back(0.5f * k - 2.0f);
    s.u.push_back(1.0f + k);
    s.v.push_back(-0.25f * k);
    s.p.push_back(0.125f * k * k);
    s.mask.push_back(k == 5 ? 1.0f : 0.0f);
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
  // Everything at the points; velocity a 3-component vector, the active vectors.
  vtkDataArray* vel = g->GetPointData()->GetVectors();
  ASSERT_NE(vel, nullptr);
  EXPECT_STREQ(vel->GetName(), "velocity");
  ASSERT_EQ(vel->GetNumberOfComponents(), 3);
  for (int k = 0; k < 12; ++k) {
    EXPECT_FLOAT_EQ(static_cast<float>(vel->GetComponent(k, 0)), s.u[k]);
    EXPECT_FLOAT_EQ(static_cast<float>(vel->GetComponent(k, 1)), s.v[k]);
    EXPECT_EQ(vel->GetComponent(k, 2), 0.0);
  }
  const char* names[] = {"vorticity", "p", "body_mask"};
  const std::vector<float>* data[] = {&s.vorticity, &s.p, &s.mask};
  for (int a = 0; a < 3; ++a) {
    vtkDataArray* c = g->GetPointData()->GetArray(names[a]);
    ASSERT_NE(c, nullptr) << names[a];
    ASSERT_EQ(c->GetNumberOfTuples(), 12);
    for (int k = 0; k < 12; ++k)
      EXPECT_FLOAT_EQ(static_cast<float>(c->GetTuple1(k)), (*data[a])[k]) << names[a];
  }
  ASSERT_NE(g->GetPointData()->GetArray("Q"), nullptr);
  EXPECT_EQ(g->GetCellData()->GetNumberOfArrays(), 0);
  EXPECT_EQ(g->GetFieldData()->GetArray("lab_frame")->GetTuple1(0), 1.0);
  EXPECT_DOUBLE_EQ(g->GetFieldData()->GetArray("TimeValue")->GetTuple1(0), 1.25);
  vtkNew<vtkXMLPolyDataReader> b;
  b->SetFileName((dir / "body" / "000003.vtp").c_str());
  b->Update();
  EXPECT_EQ(b->GetOutput()->GetNumberOfPoints(), 3);
  EXPECT_EQ(b->GetOutput()->GetNumberOfPolys(), 1);
  EXPECT_DOUBLE_EQ(b->GetOutput()->GetFieldData()->GetArray("CT")->GetTuple1(0), 0.42);
  EXPECT_EQ(b->GetOutput()->GetPointData()->GetNumberOfArrays(), 0); // no wall data given
  // With the wall's data (O-grid runs) the body file carries it at its points.
  s.wall_pressure = {0.5f, -0.25f, 0.125f};
  s.wall_vorticity = {10.0f, -20.0f, 3.5f};
  s.wall_arc = {0.0f, 1.0f, 1.75f};
  write_snapshot(dir, 4, s);
  vtkNew<vtkXMLPolyDataReader> bw;
  bw->SetFileName((dir / "body" / "000004.vtp").c_str());
  bw->Update();
  const char* wall_names[] = {"p", "vorticity", "arc"};
  const std::vector<float>* wall_data[] = {&s.wall_pressure, &s.wall_vorticity, &s.wall_arc};
  for (int a = 0; a < 3; ++a) {
    vtkDataArray* c = bw->GetOutput()->GetPointData()->GetArray(wall_names[a]);
    ASSERT_NE(c, nullptr) << wall_names[a];
    ASSERT_EQ(c->GetNumberOfTuples(), 3);
    for (int k = 0; k < 3; ++k)
      EXPECT_FLOAT_EQ(static_cast<float>(c->GetTuple1(k)), (*wall_data[a])[k]) << wall_names[a];
  }
  write_pvd(dir / "fields.pvd", {{0.5, "fields/000000.vtr"}, {1.25, "fields/000003.vtr"}});
  const auto e = read_pvd(dir / "fields.pvd");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_DOUBLE_EQ(e[1].first, 1.25);
  EXPECT_EQ(e[1].second, "fields/000003.vtr");
  fs::remove_all(dir);
}

// Q of a solid-body rotation (u, v) = (-y, x) is +1 (rotation wins), of a pure strain
// (u, v) = (x, -y) it is -1; linear fields, so the differences are exact on any spacing.
TEST(FieldOutput, QCriterionOfRotationAndStrain) {
  FieldSnapshot s;
  s.x = {-1.0, -0.3, 0.0, 0.7, 1.5};
  s.y = {-0.5, 0.0, 0.2, 1.0};
  for (int pass = 0; pass < 2; ++pass) {
    s.u.clear();
    s.v.clear();
    for (double y : s.y)
      for (double x : s.x) {
        s.u.push_back(static_cast<float>(pass == 0 ? -y : x));
        s.v.push_back(static_cast<float>(pass == 0 ? x : -y));
      }
    const std::vector<float> q = q_criterion(s);
    ASSERT_EQ(q.size(), 20u);
    for (float v : q)
      EXPECT_NEAR(v, pass == 0 ? 1.0 : -1.0, 1e-6);
  }
}

// A heave-frame snapshot moved to the lab: coordinates and outline up by h, the vertical
// velocity up by hdot, the pressure loses hddot y of the moving grid.
TEST(FieldOutput, ShiftToTheLabFrame) {
  FieldSnapshot s;
  s.x = {0.0, 1.0};
  s.y = {-1.0, 2.0};
  s.u = s.v = s.p = s.vorticity = s.mask = std::vector<float>(4, 0.0f);
  s.outline = {{0.5, 0.0}};
  s.lab_frame = false;
  shift_to_lab_frame(s, 0.3, -0.5, 2.0);
  EXPECT_DOUBLE_EQ(s.y[0], -0.7);
  EXPECT_DOUBLE_EQ(s.y[1], 2.3);
  EXPECT_DOUBLE_EQ(s.outline[0].y, 0.3);
  EXPECT_FLOAT_EQ(s.v[3], -0.5f);
  EXPECT_FLOAT_EQ(s.p[0], 2.0f);  // -hddot * y at y = -1 (frame coordinates)
  EXPECT_FLOAT_EQ(s.p[2], -4.0f); // at y = 2
  EXPECT_TRUE(s.lab_frame);
  EXPECT_DOUBLE_EQ(s.frame_shift_y, 0.3);
}
