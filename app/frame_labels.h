#pragma once
// Shared by `wap render` and `wap run --render`: the labels of a frame, and the conversion
// of a solver snapshot into the renderer's frame.
#include "field_output.h"
#include "vorticity_scene.h"

#include <cstdio>
#include <string>

namespace wap::cli {

inline std::vector<std::string> frame_labels(double t, double h, double theta, double CT) {
  char a[64], b[96];
  std::snprintf(a, sizeof a, "t U/C = %.2f", t);
  std::snprintf(b, sizeof b, "h/C = %+.2f   theta = %+.1f deg   C_T = %+.2f", h,
                theta * 57.29577951308232, CT);
  return {a, b};
}

inline render::VorticityFrame to_frame(const FieldSnapshot& s, const std::string& title) {
  render::VorticityFrame f;
  f.x = s.x;
  f.y = s.y;
  f.omega = s.vorticity;
  for (const Vec2& p : s.outline)
    f.outline.push_back({p.x, p.y});
  f.t = s.t;
  f.title = title;
  f.labels = frame_labels(s.t, s.h, s.theta, s.CT);
  return f;
}

} // namespace wap::cli
