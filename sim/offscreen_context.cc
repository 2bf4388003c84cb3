#include "sim/offscreen_context.h"

#include <GL/osmesa.h>

#include <atomic>

namespace hmp::sim {
namespace {

std::atomic<int> live_contexts{0};

}  // namespace

OffscreenContext::OffscreenContext(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw OffscreenContextError("OffscreenContext: buffer size " + std::to_string(width) + "x" +
                                std::to_string(height) + " must be positive");
  }
  // Depth 24 and stencil 8 like a window; MuJoCo's shadows and reflections use the stencil.
  OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (context == nullptr) {
    throw OffscreenContextError(
        "OffscreenContext: OSMesaCreateContextExt failed (is libosmesa6 installed and Mesa's "
        "llvmpipe driver available?)");
  }
  context_ = context;
  buffer_.resize(static_cast<size_t>(width_) * height_ * 4);
  try {
    MakeCurrent();
  } catch (...) {
    OSMesaDestroyContext(context);
    throw;
  }
  ++live_contexts;
}

OffscreenContext::~OffscreenContext() {
  OSMesaContext context = static_cast<OSMesaContext>(context_);
  if (OSMesaGetCurrentContext() == context) {
    // Unbind first so that no thread is left with a dangling current context.
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  }
  OSMesaDestroyContext(context);
  --live_contexts;
}

void OffscreenContext::MakeCurrent() {
  OSMesaContext context = static_cast<OSMesaContext>(context_);
  if (OSMesaGetCurrentContext() == context) return;
  if (!OSMesaMakeCurrent(context, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw OffscreenContextError("OffscreenContext: OSMesaMakeCurrent failed for a " +
                                std::to_string(width_) + "x" + std::to_string(height_) + " buffer");
  }
}

std::string OffscreenContext::Description() {
  MakeCurrent();
  // glGetString is exported by libOSMesa itself; looking it up avoids linking libGL, which
  // MuJoCo's GL loader would prefer over OSMesa.
  using GetStringFn = const unsigned char* (*)(unsigned int);
  auto get_string = reinterpret_cast<GetStringFn>(OSMesaGetProcAddress("glGetString"));
  if (get_string == nullptr) return "OSMesa (unknown renderer)";
  const unsigned char* renderer = get_string(GL_RENDERER);
  const unsigned char* version = get_string(GL_VERSION);
  return std::string(renderer ? reinterpret_cast<const char*>(renderer) : "?") + " / OpenGL " +
         (version ? reinterpret_cast<const char*>(version) : "?");
}

int OffscreenContext::LiveCount() { return live_contexts.load(); }

}  // namespace hmp::sim
