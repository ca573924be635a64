#pragma once
// One OSMesa context with its own colour buffer: the only place that knows about OSMesa.
// A context is current in one thread at a time, and only while a Binding holds it.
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

  // The context and its buffer bound to the calling thread while the binding lives, and
  // never longer: Mesa keeps each thread's current context in thread-local storage and
  // touches it on that thread's next bind, so a context left current and then destroyed
  // from another thread (a pool's threads outlive the renderers they drew with) would leave
  // that pointer dangling.
  class Binding {
   public:
    explicit Binding(GlContext& context);
    ~Binding();
    Binding(const Binding&) = delete;
    Binding& operator=(const Binding&) = delete;
  };

  int width() const { return width_; }
  int height() const { return height_; }
  // RGBA bytes, bottom row first (OpenGL's order), valid after glFinish.
  const std::uint8_t* pixels() const { return buffer_.data(); }
  std::string version() const { return version_; }

 private:
  void make_current();
  static void release_current();

  OSMesaContext context_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> buffer_;
  std::string version_;
};

}  // namespace gyrorig::renders
