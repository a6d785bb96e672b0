#pragma once
// An MP4 (H.264, yuv420p) from rendered frames, encoded by an ffmpeg process
// fed raw RGBA through a pipe (toolchain notes: libx264 from Debian's ffmpeg).
// The file is written under a temporary name and renamed by finish(), so it
// is complete or absent.

#include <string>

#include "prehend/engine/renderer.h"

namespace prehend {

class VideoWriter {
 public:
  /// Starts the encoder. Throws std::runtime_error when ffmpeg cannot be
  /// started (not installed: "apt install ffmpeg").
  VideoWriter(const std::string& path, int width, int height, double fps);
  /// Without finish(): stops the encoder and removes the partial file.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Appends one frame (its size must be the writer's).
  void add(const Image& frame);
  /// Waits for the encoder and renames the file into place; throws with
  /// ffmpeg's last message when it failed.
  void finish();

  int frames() const { return frames_; }

 private:
  std::string path_, partial_, log_;
  int width_, height_;
  int pipe_ = -1;
  int pid_ = -1;
  int frames_ = 0;
};

}  // namespace prehend
