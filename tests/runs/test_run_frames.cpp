// The heave-following frame of a generic (prescribed-motion) Cartesian run: the grid follows
// the body's y(t), the far field moves at (1, -y'), the forces are corrected for the frame's
// acceleration. On the prescribed heave-and-pitch foil, coarsened, it must give the inertial
// frame's forces and write its fields in the lab.
#include "case_config.h"
#include "history_compare.h"
#include "pvd.h"
#include "run.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <gtest/gtest.h>
#include <unistd.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRectilinearGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLRectilinearGridReader.h>

using namespace wap;
namespace fs = std::filesystem;

TEST(GenericRun, HeaveFrameGivesTheInertialFramesForces) {
  const std::string dir = std::string(WAP_SOURCE_DIR) + "/cases/validation/";
  const fs::path root = fs::temp_directory_path() / ("wap_gframes_" + std::to_string(::getpid()));
  fs::remove_all(root);
  for (const std::string frame : {"inertial", "heave"}) {
    CaseConfig c = load_case(dir + "heave_pitch_foil_cartesian.toml");
    ASSERT_TRUE(c.flow);
    FlowCase& f = *c.flow;
    f.dx = 0.04;
    f.t_end = 3.0;
    f.average_from = 1.0;
    f.fields_every = 1.5;
    f.control_volume = false;
    f.frame = frame;
    if (frame == "heave") { // the box only round the pivot: the body no longer heaves
      f.box_y_min = -0.6;
      f.box_y_max = 0.6;
    }
    ASSERT_EQ(run_prescribed(c, root / frame, {}), 0);
  }
  const History in = read_history((root / "inertial" / "timeseries.csv").string());
  const History hv = read_history((root / "heave" / "timeseries.csv").string());
  const HistoryComparison cmp = compare_histories(hv, in, 1.0, 3.0);
  for (const QuantityComparison& q : cmp.quantities) {
    std::printf("%s: mean %.4f / %.4f, rms %.4f / %.4f, corr %.4f, rel. rms diff %.4f "
                "(heave / inertial)\n",
                q.name.c_str(), q.mean, q.mean_ref, q.rms, q.rms_ref, q.correlation,
                q.rel_rms_diff);
    SCOPED_TRACE(q.name);
    // Without the frame's acceleration correction C_L would be off by A h'' / q (about
    // 0.5 rms here); a wrong sign of the far field's -y' breaks the correlation.
    EXPECT_GT(q.correlation, 0.97);
    EXPECT_LT(q.rel_rms_diff, 0.25);
  }
  // Both frames' last field file covers the lab crop box [-1.5, 1.5] in y (to a cell of the
  // stretched grid beyond the refined box), not a box moved with the heave (h(3) = -0.29;
  // the inertial frame's box followed -h until the eighth session).
  for (const std::string frame : {"inertial", "heave"}) {
    const auto fields = read_pvd(root / frame / "fields.pvd");
    ASSERT_EQ(fields.size(), 3u);
    vtkNew<vtkXMLRectilinearGridReader> r;
    r->SetFileName((root / frame / fields.back().second).c_str());
    r->Update();
    double range[2];
    r->GetOutput()->GetYCoordinates()->GetRange(range);
    SCOPED_TRACE(frame);
    EXPECT_NEAR(range[0], -1.5, 0.1);
    EXPECT_NEAR(range[1], 1.5, 0.1);
  }
  // The heave frame's last field file is in the lab: the body outline at the lab height.
  const auto bodies = read_pvd(root / "heave" / "body.pvd");
  ASSERT_EQ(bodies.size(), 3u);
  vtkNew<vtkXMLPolyDataReader> b;
  b->SetFileName((root / "heave" / bodies.back().second).c_str());
  b->Update();
  double y = 0.0;
  const vtkIdType n = b->GetOutput()->GetNumberOfPoints();
  for (vtkIdType k = 0; k < n; ++k)
    y += b->GetOutput()->GetPoint(k)[1] / n;
  const double h = 0.5 * std::sin(2 * M_PI * 0.2 * 3.0); // y_amp sin(2 pi y_freq t)
  // h(3) = -0.29; the centroid is within 0.4 sin(theta) < 0.14 of the pivot (in the solver's
  // frame the outline would sit round y = 0)
  EXPECT_NEAR(y, h, 0.15);
  EXPECT_GT(std::abs(h), 0.25);
  fs::remove_all(root);
}
