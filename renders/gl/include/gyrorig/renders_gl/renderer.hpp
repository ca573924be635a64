#pragma once
// Draws a FrameScene with OpenGL under OSMesa, on the CPU, without any display.
#include <memory>
#include <stdexcept>
#include <string>

#include "gyrorig/renders/camera_spec.hpp"
#include "gyrorig/renders/frame_scene.hpp"
#include "gyrorig/renders/image.hpp"

namespace gyrorig::renders {

// No usable OpenGL context: OSMesa missing, failing, or the frame too large for it.
class GlUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Loads OSMesa if it is not yet loaded (it is loaded at run time, not linked: src/gl_api.hpp);
// throws GlUnavailable with the reason when it cannot be. Cheap after the first call.
void require_gl();

// The renderer owns one GL context (see src/gl_context.hpp) and the drawing state kept apart from
// it: unit shapes compiled once, the camera's matrices and the light. One Renderer per
// thread; frames drawn from the same scene are byte-identical in any thread.
class Renderer {
 public:
  // Throws GlUnavailable when no context can be had, std::invalid_argument on a bad camera.
  explicit Renderer(const CameraSpec& camera);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // The frame at the camera's resolution: lit, depth-tested, supersampled and box-filtered.
  RgbImage render(const FrameScene& scene);

  const CameraSpec& camera() const;
  std::string gl_version() const;  // GL_VERSION of the context, e.g. "4.5 (Compatibility ...)"

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gyrorig::renders
