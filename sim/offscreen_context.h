#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace hmp::sim {

// Thrown when no off-screen OpenGL context can be made (OSMesa missing or refusing).
class OffscreenContextError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An OSMesa (Mesa software, llvmpipe) OpenGL context that owns its own default framebuffer, so
// rendering needs no display, no GLFW and no EGL. The constructor creates the context and makes it
// current on the calling thread; the destructor destroys it. Not copyable or movable: MuJoCo's
// mjrContext refers to the GL objects of exactly this context.
//
// MuJoCo renders into its own framebuffer object (mjFB_OFFSCREEN), so the OSMesa default buffer is
// only there to make the context current and can stay small.
class OffscreenContext {
 public:
  // Creates an RGBA context with a 24-bit depth and 8-bit stencil buffer, backed by a
  // width x height default framebuffer. Throws OffscreenContextError on failure.
  explicit OffscreenContext(int width = 64, int height = 64);
  ~OffscreenContext();

  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // Makes this context current on the calling thread (cheap when it already is).
  // Throws OffscreenContextError on failure.
  void MakeCurrent();

  // "llvmpipe (LLVM ...) / OpenGL 4.5 ..." style description, for logs. Makes the context current.
  std::string Description();

  // Number of contexts alive in this process; lets tests check that a headless run without
  // frames never created one.
  static int LiveCount();

 private:
  void* context_ = nullptr;  // OSMesaContext, kept opaque so that users need no GL headers.
  int width_;
  int height_;
  std::vector<unsigned char> buffer_;  // Default framebuffer, RGBA8.
};

}  // namespace hmp::sim
