#include "ui/headless/offscreen.h"

#include <GL/osmesa.h>

#include "ui/gl_loader.h"

namespace snakesim::ui {

OffscreenContext::OffscreenContext(int width, int height)
    : buffer_(static_cast<std::size_t>(width) * height * 4), width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    error_ = "bad image size";
    return;
  }
  const int core[] = {OSMESA_FORMAT,
                      OSMESA_RGBA,
                      OSMESA_DEPTH_BITS,
                      0,
                      OSMESA_PROFILE,
                      OSMESA_CORE_PROFILE,
                      OSMESA_CONTEXT_MAJOR_VERSION,
                      3,
                      OSMESA_CONTEXT_MINOR_VERSION,
                      3,
                      0};
  OSMesaContext c = OSMesaCreateContextAttribs(core, nullptr);
  if (!c) {
    const int compat[] = {
        OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
    c = OSMesaCreateContextAttribs(compat, nullptr);
  }
  if (!c) {
    error_ = "OSMesa cannot create an OpenGL context";
    return;
  }
  ctx_ = c;
  if (!make_current()) {
    error_ = "OSMesa cannot make its context current";
    return;
  }
  if (!LoadGl(reinterpret_cast<GlGetProcAddress>(&OSMesaGetProcAddress)))
    error_ = "cannot load OpenGL 3 functions through OSMesa";
}

bool OffscreenContext::make_current() {
  return ctx_ && OSMesaMakeCurrent(static_cast<OSMesaContext>(ctx_), buffer_.data(), GL_UNSIGNED_BYTE, width_,
                                   height_);
}

OffscreenContext::~OffscreenContext() {
  if (ctx_) OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
}

}  // namespace snakesim::ui
