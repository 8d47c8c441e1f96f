#pragma once
// Movies from PNG frames through ffmpeg (H.264 mp4 for browsers and VLC, VP9 webm).
#include <filesystem>
#include <string>

namespace wap::render {

// frames: a printf pattern such as DIR/frame_%05d.png. Throws std::runtime_error (with
// ffmpeg's exit status) on failure.
void encode_movie(const std::string& frames_pattern, double fps, const std::filesystem::path& out,
                  bool webm);

struct MovieInfo {
  std::string codec;
  int frames = 0;
  double duration = 0.0;
  int width = 0, height = 0;
};
// ffprobe's view of a movie.
MovieInfo probe_movie(const std::filesystem::path& movie);

} // namespace wap::render
