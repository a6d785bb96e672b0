#pragma once
// Off-screen rendering of a DrawList with OSMesa (llvmpipe, GL 3.3 core),
// Blinn-Phong shading, multisample anti-aliasing. One Renderer owns one GL
// context; images are RGBA, top row first.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "prehend/engine/draw_list.h"

namespace prehend {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  ///< top row first
};

class Renderer {
 public:
  /// `samples`: multisample anti-aliasing (up to what llvmpipe offers, 4;
  /// 0 or 1: none). Throws std::runtime_error when no GL context can be made.
  Renderer(int width, int height, int samples = 4);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  Image render(const DrawList& list);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes a PNG (to a temporary name, then renamed).
void write_png(const std::string& path, const Image& image);

}  // namespace prehend
