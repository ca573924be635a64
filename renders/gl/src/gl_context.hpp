#pragma once
// One OSMesa context with its own colour buffer: the only place that knows about OSMesa.
// A context is current in one thread at a time; use one per thread.
#include <GL/osmesa.h>

#include <cstdint>
#include <string>
#include <vector>

namespace gyrorig::renders {

class GlContext {
 public:
  // RGBA colour, 24-bit depth, compatibility profile (the fixed-function pipeline draws
  // everything renders needs). Throws GlUnavailable when OSMesa cannot give a context.
  GlContext(int width_px, int height_px);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Binds the context and its buffer to the calling thread.
  void make_current();
  int width() const { return width_; }
  int height() const { return height_; }
  // RGBA bytes, bottom row first (OpenGL's order), valid after glFinish.
  const std::uint8_t* pixels() const { return buffer_.data(); }
  std::string version() const { return version_; }

 private:
  OSMesaContext context_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> buffer_;
  std::string version_;
};

}  // namespace gyrorig::renders
