#include "prehend/engine/video.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace prehend {
namespace {

std::string last_lines(const std::string& file, int count) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  std::string out;
  for (std::size_t i = lines.size() > std::size_t(count) ? lines.size() - count : 0; i < lines.size(); ++i)
    out += (out.empty() ? "" : " | ") + lines[i];
  return out;
}

}  // namespace

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps)
    : path_(path), partial_(path + ".partial.mp4"), log_(path + ".ffmpeg.log"), width_(width), height_(height) {
  if (width < 2 || height < 2 || !(fps > 0.0)) throw std::runtime_error("video: bad size or frame rate");
  // A writer whose encoder died must get EPIPE from write(), not be killed.
  std::signal(SIGPIPE, SIG_IGN);
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error(std::string("video: pipe: ") + std::strerror(errno));
  char size[32], rate[32];
  std::snprintf(size, sizeof size, "%dx%d", width, height);
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  // Odd sizes are padded by one pixel: yuv420p needs even ones.
  std::vector<std::string> args = {"ffmpeg", "-nostdin", "-hide_banner", "-loglevel", "error", "-y",
                                   "-f", "rawvideo", "-pix_fmt", "rgba", "-s", size, "-r", rate, "-i", "-",
                                   "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-preset", "veryfast",
                                   "-crf", "20", "-pix_fmt", "yuv420p", "-movflags", "+faststart",
                                   "-f", "mp4", partial_};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], 0);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[0]);
  if (rc != 0) {
    close(fds[1]);
    std::remove(log_.c_str());
    throw std::runtime_error(std::string("video: cannot start ffmpeg (") + std::strerror(rc) +
                             "); install it, e.g. apt install ffmpeg, or leave out --video");
  }
  pipe_ = fds[1];
  pid_ = pid;
}

VideoWriter::~VideoWriter() {
  if (pid_ < 0) return;
  if (pipe_ >= 0) close(pipe_);
  int status = 0;
  waitpid(pid_, &status, 0);
  std::remove(partial_.c_str());
  std::remove(log_.c_str());
}

void VideoWriter::add(const Image& frame) {
  if (pid_ < 0) throw std::logic_error("video: add() after finish()");
  if (frame.width != width_ || frame.height != height_) throw std::runtime_error("video: frame size changed");
  const std::uint8_t* p = frame.rgba.data();
  std::size_t left = frame.rgba.size();
  while (left > 0) {
    const ssize_t n = write(pipe_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("video: ffmpeg stopped taking frames: " + last_lines(log_, 3));
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  ++frames_;
}

void VideoWriter::finish() {
  if (pid_ < 0) return;
  close(pipe_);
  pipe_ = -1;
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  const std::string message = last_lines(log_, 3);
  std::remove(log_.c_str());
  if (!ok) {
    std::remove(partial_.c_str());
    throw std::runtime_error("video: ffmpeg failed" + (message.empty() ? std::string() : ": " + message));
  }
  if (std::rename(partial_.c_str(), path_.c_str()) != 0)
    throw std::runtime_error("video: cannot rename " + partial_ + " to " + path_ + ": " + std::strerror(errno));
}

}  // namespace prehend
