// wap render RUN: PNG frames, a strip of snapshots and a movie of the vorticity field, all
// off-screen (OSMesa; no display needed).
#include "case_config.h"
#include "cli_util.h"
#include "commands.h"
#include "error.h"
#include "field_reader.h"
#include "frame_labels.h"
#include "movie.h"
#include "paraview_view.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <unistd.h>

namespace wap::cli {

namespace fs = std::filesystem;

namespace {
struct RenderOptions {
  std::string run, movie;
  bool webm = false, no_movie = false;
  std::string follow = "heave";
  double range = 20.0, fps = 30.0;
  int width = 1280, height = 720, snapshots = 0, every = 1;
  std::vector<double> view;
};
} // namespace

Action add_render(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "PNG frames, a snapshot strip and a movie of a run's vorticity (no display needed)");
  cmd->add_option("RUN", o->run, "Run directory with fields.pvd")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--range", o->range, "Colormap range: omega_z C/U in [-range, range]")
      ->check(in_range(0, 1e6, true))
      ->capture_default_str();
  cmd->add_option("--width", o->width, "Frame width (pixels)")
      ->check(CLI::Range(64, 8192))
      ->capture_default_str();
  cmd->add_option("--height", o->height, "Frame height (pixels)")
      ->check(CLI::Range(64, 8192))
      ->capture_default_str();
  cmd->add_option("--view", o->view,
                  "View box x0 x1 y0 y1 (chords); default x in [-1, 4], the frame's aspect")
      ->expected(4);
  cmd->add_option("--follow", o->follow,
                  "none: fixed view; heave: centred on the foil in y; both: in x and y")
      ->check(CLI::IsMember({"none", "heave", "both"}))
      ->capture_default_str();
  cmd->add_option("--every", o->every, "Render every k-th field output")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--movie", o->movie, "Movie file (default RUN/movie.mp4, or .webm with --webm)");
  cmd->add_flag("--webm", o->webm, "VP9 webm instead of H.264 mp4");
  cmd->add_flag("--no-movie", o->no_movie, "Frames only");
  cmd->add_option("--fps", o->fps, "Movie frames per second")
      ->check(in_range(0.1, 240))
      ->capture_default_str();
  cmd->add_option("--snapshots", o->snapshots,
                  "Also write RUN/snapshots.png: N instants evenly spread, in a 3-column strip")
      ->check(CLI::Range(0, 64));
  return [o]() {
    const fs::path run = o->run;
    std::string title = run.filename().string();
    if (fs::exists(run / "case.toml")) {
      try {
        title = load_case(run / "case.toml").name;
      } catch (const InputError&) {
      }
    }
    require_fields(run);
    const auto entries = render::list_fields(run);
    render::SceneOptions so;
    so.width = o->width;
    so.height = o->height;
    so.range = o->range;
    so.follow = o->follow == "none"    ? render::SceneOptions::Follow::none
                : o->follow == "heave" ? render::SceneOptions::Follow::heave
                                       : render::SceneOptions::Follow::both;
    if (o->view.size() == 4) {
      so.view = {o->view[0], o->view[1], o->view[2], o->view[3]};
      if (!(so.view[1] > so.view[0] && so.view[3] > so.view[2]))
        throw InputError("--view: need x0 < x1 and y0 < y1");
    } else {
      // x in [-1, 4], narrowed to the fields' own extent (a generic run's crop box is smaller).
      const render::LoadedFrame first = render::load_frame(entries.front());
      const double x0 = std::max(-1.0, first.frame.x.front()),
                   x1 = std::min(4.0, first.frame.x.back());
      const double half = 0.5 * (x1 - x0) * so.height / so.width;
      so.view = {x0, x1, -half, half};
    }
    render::VorticityRenderer renderer(so);
    fs::create_directories(run / "frames");
    for (const auto& old : fs::directory_iterator(run / "frames"))
      if (old.path().extension() == ".png")
        fs::remove(old.path());
    const bool tty = isatty(fileno(stderr));
    const auto t0 = std::chrono::steady_clock::now();
    int written = 0;
    for (std::size_t k = 0; k < entries.size(); k += o->every) {
      render::LoadedFrame lf = render::load_frame(entries[k]);
      lf.frame.title = title;
      lf.frame.labels = frame_labels(lf.frame.t, lf.h, lf.theta, lf.CT);
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05d.png", written++);
      render::write_png(renderer.render(lf.frame), (run / "frames" / name).string());
      if (tty)
        std::fprintf(stderr, "\r  frame %d/%zu", written,
                     (entries.size() + o->every - 1) / o->every);
    }
    if (tty)
      std::fprintf(stderr, "\n");
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << "wrote " << written << " frames to " << (run / "frames").string() << " ("
              << num(written / secs, 3) << " frames/s, reading included)\n";
    if (o->snapshots > 0) {
      render::SceneOptions small = so;
      small.width = so.width / 2;
      small.height = so.height / 2;
      small.colorbar = false; // one range for the strip; the caption states it
      render::VorticityRenderer r2(small);
      std::vector<render::Image> tiles;
      const int n = std::min<int>(o->snapshots, static_cast<int>(entries.size()));
      for (int k = 0; k < n; ++k) {
        const std::size_t idx = n == 1 ? entries.size() - 1 : k * (entries.size() - 1) / (n - 1);
        render::LoadedFrame lf = render::load_frame(entries[idx]);
        lf.frame.title = "t" + std::to_string(k + 1);
        lf.frame.labels = {frame_labels(lf.frame.t, lf.h, lf.theta, lf.CT)[0]};
        tiles.push_back(r2.render(lf.frame));
      }
      render::write_png(render::tile(tiles, std::min(3, n)), (run / "snapshots.png").string());
      std::cout << "wrote " << (run / "snapshots.png").string() << "\n";
    }
    if (!o->no_movie && written > 0) {
      const fs::path movie =
          o->movie.empty() ? run / (o->webm ? "movie.webm" : "movie.mp4") : fs::path(o->movie);
      render::encode_movie((run / "frames" / "frame_%05d.png").string(), o->fps, movie, o->webm);
      const render::MovieInfo mi = render::probe_movie(movie);
      std::cout << "wrote " << movie.string() << " (" << mi.codec << ", " << mi.frames
                << " frames, " << num(mi.duration, 3) << " s)\n";
    }
    return 0;
  };
}

} // namespace wap::cli
