// The video of an offline render: DIR/frames/NNNNNN.png and DIR/audio.wav muxed into DIR/video.mp4 by
// the ffmpeg program (H.264 by libx264, AAC), single-threaded and with ffmpeg's bit-exact flags and no
// metadata, so the same frames and sound give the same bytes. The sound in the video is stereo: a
// stereo or binaural render as it is; Ambisonics (AmbiX: W, Y first) as the mid-side pair
// L = ½(W + Y), R = ½(W − Y); other speaker layouts as their first two channels (the WAV keeps them all).
// Written to a temporary name and renamed, so a failed encode leaves no half file.
//
//     std::string why = versor::app::encode_video({.folder = "out", .fps = 30, .channels = 2});
//     // "" when out/video.mp4 was made; else why not ("ffmpeg is not installed", its exit code, ...)
#pragma once

#include <filesystem>
#include <string>

namespace versor::app {

struct VideoJob {
  std::filesystem::path folder;  // holds frames/ and audio.wav; gets video.mp4
  double fps = 30;
  int channels = 2;
  bool ambisonics = false;  // the WAV is AmbiX B-format
};

// Whether the ffmpeg program is on PATH.
[[nodiscard]] bool have_ffmpeg();
// "" on success, else what went wrong.
[[nodiscard]] std::string encode_video(const VideoJob& job);

}  // namespace versor::app
