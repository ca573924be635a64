#include "gl_context.hpp"

#include "gl_api.hpp"

#include "gyrorig/renders_gl/renderer.hpp"

namespace gyrorig::renders {

GlContext::GlContext(int width_px, int height_px) : width_(width_px), height_(height_px) {
  if (width_px <= 0 || height_px <= 0) {
    throw GlUnavailable("an OpenGL buffer needs a positive size, not " + std::to_string(width_px) +
                        "x" + std::to_string(height_px));
  }
  GLint max_size[2] = {0, 0};
  context_ = gl().CreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (context_ == nullptr) {
    throw GlUnavailable("OSMesa could not create an OpenGL context (is libosmesa6 installed?)");
  }
  buffer_.resize(4 * static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px));
  if (!gl().MakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_px, height_px)) {
    gl().DestroyContext(context_);
    throw GlUnavailable("OSMesa could not bind a " + std::to_string(width_px) + "x" +
                        std::to_string(height_px) + " buffer to its OpenGL context");
  }
  gl().GetIntegerv(GL_MAX_VIEWPORT_DIMS, max_size);
  const auto* version = reinterpret_cast<const char*>(gl().GetString(GL_VERSION));
  if (version == nullptr || width_px > max_size[0] || height_px > max_size[1]) {
    gl().DestroyContext(context_);
    throw GlUnavailable(version == nullptr
                            ? "OpenGL reports no version: calls are not reaching OSMesa "
                              "(is libGL linked before libOSMesa?)"
                            : "the frame is larger than OSMesa's largest viewport (" +
                                  std::to_string(max_size[0]) + "x" + std::to_string(max_size[1]) +
                                  ")");
  }
  version_ = version;
  release_current();
}

GlContext::~GlContext() {
  if (context_ != nullptr) gl().DestroyContext(context_);
}

void GlContext::make_current() {
  if (!gl().MakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw GlUnavailable("OSMesa could not make its context current");
  }
}

void GlContext::release_current() { gl().MakeCurrent(nullptr, nullptr, 0, 0, 0); }

GlContext::Binding::Binding(GlContext& context) { context.make_current(); }

GlContext::Binding::~Binding() { release_current(); }

}  // namespace gyrorig::renders
