#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/image_io.h"
#include "sim/offscreen_context.h"

namespace hmp::sim {

// Thrown for bad render options, unknown camera or body names, and MuJoCo render setup failures.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Off-screen render settings. The defaults are the fast ones measured on the 2-core llvmpipe
// machine (see BenchRender): no multisampling and no reflections. Shadows are on with a 1024 map;
// turning them off roughly doubles the frame rate.
struct RenderOptions {
  int width = 640;           // Pixels; must be even for the MP4 path (yuv420p).
  int height = 480;          // Pixels; must be even for the MP4 path (yuv420p).
  int shadow_size = 1024;    // Shadow map texture size (pixels per side); the main speed knob.
  int multisamples = 0;      // Off-screen MSAA samples; 4 looks smoother and costs ~2x.
  bool shadows = true;       // mjRND_SHADOW.
  bool reflections = false;  // mjRND_REFLECTION (reflective floors render the scene twice).
  bool skybox = true;        // mjRND_SKYBOX, when the model has a skybox texture.
  int max_geoms = 10000;     // Capacity of the abstract scene.
};

// Which camera a frame is taken from.
enum class CameraMode {
  kTracking,  // mjCAMERA_TRACKING: looks at the centre of mass of body `target`'s subtree
              // (for "torso": the whole robot) from distance/azimuth/elevation; no smoothing.
  kFixed,     // mjCAMERA_FIXED: the model camera named `target`.
  kFree,      // mjCAMERA_FREE: looks at `lookat`; by default MuJoCo's whole-model view.
  kFollow,    // sim/follow_camera.h: keeps the robot in view (path ahead, occlusion by mj_ray);
              // resolved per frame by FrameRecorder, MakeCamera gives its first-frame fallback.
};

struct CameraSpec {
  CameraMode mode = CameraMode::kTracking;
  std::string target = "torso";  // Body (tracking) or model camera (fixed) name.
  double distance = 4.0;         // Metres from the tracked body (tracking, free).
  double azimuth_deg = 135.0;    // MuJoCo azimuth: 90 looks along +y, 180 along -x.
  double elevation_deg = -20.0;  // Negative looks down.
  // Free camera only: use mjv_defaultFreeCamera (centre and extent of the model) when true,
  // else look at `lookat` with the distance and angles above.
  bool free_default = true;
  std::array<double, 3> lookat = {0.0, 0.0, 1.0};
  // Follow camera only: a picture-in-picture of the world's "overview" camera (else the free
  // default) in the top-right corner, and the time / mode / segment text overlay.
  bool picture_in_picture = false;
  bool text_overlay = true;

  static CameraSpec Tracking(const std::string& body = "torso");
  static CameraSpec Fixed(const std::string& camera_name);
  static CameraSpec Free();
  static CameraSpec Follow(bool picture_in_picture = false);

  // Parses the CLI's --camera value: "" or "track" -> tracking "torso"; "track:BODY" -> tracking
  // BODY; "free" -> default free camera; "follow" -> the following camera, "follow:pip" with a
  // picture-in-picture; anything else -> the fixed model camera of that name.
  static CameraSpec Parse(const std::string& text);
};

// Renders frames of one model off-screen with MuJoCo's renderer on an OSMesa context.
//
// Construction creates the GL context; nothing GL-related happens before, so a headless run that
// wants no frames simply never constructs a Renderer. The model must outlive the Renderer and keep
// its sizes; its visual fields are not modified: the off-screen size, shadow map size and
// multisampling are applied to a shallow copy of the mjModel struct that is handed only to
// mjr_makeContext (they are read nowhere else).
//
// A Renderer is bound to the thread that uses it (OpenGL contexts are per thread); Render() makes
// its context current, so several Renderers can take turns on one thread.
class Renderer {
 public:
  Renderer(const mjModel* model, const RenderOptions& options = {});
  ~Renderer();

  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Resolves names in `spec` against the model. Throws RenderError naming the missing body or
  // camera and the available ones.
  mjvCamera MakeCamera(const CameraSpec& spec) const;

  // Renders the state in `data` (positions must be up to date, e.g. after mj_forward or mj_step)
  // and returns RGB8 rows top-down. `data` is not modified: mjv_updateScene takes a non-const
  // pointer only for its scratch stack, which it restores.
  Image Render(const mjData* data, const CameraSpec& spec = {});
  Image Render(const mjData* data, const mjvCamera& camera);
  // Same, into `out` (resized if needed) so that a video loop reuses one buffer.
  void Render(const mjData* data, const mjvCamera& camera, Image* out);

  const RenderOptions& options() const { return options_; }
  const mjModel* model() const { return model_; }
  // For advanced use (e.g. segmentation flags mjRND_SEGMENT / mjRND_IDCOLOR, visual groups).
  // Flags persist across Render() calls.
  mjvScene& scene() { return scene_; }
  mjvOption& visual_options() { return vis_options_; }
  // Renderer/driver string, for logs and benchmark records.
  std::string GlDescription() { return context_.Description(); }

  // Decorations added to every frame after the model's geoms (markers of a plan, say): called
  // with the updated scene, it may append geoms up to scene->maxgeom. Empty: none.
  using Overlay = std::function<void(mjvScene*)>;
  void SetOverlay(Overlay overlay) { overlay_ = std::move(overlay); }

  // Text drawn over every frame (MuJoCo's overlay font): top-left and its second column. Empty:
  // none.
  void SetText(std::string left, std::string right = "") {
    text_left_ = std::move(left);
    text_right_ = std::move(right);
  }
  // A second view drawn into the top-right third of every frame, framed; none: off.
  void SetPictureInPicture(std::optional<mjvCamera> camera) { pip_ = camera; }

  // Segmentation (mjRND_SEGMENT + mjRND_IDCOLOR, MuJoCo 2.2.2): renders the state from `camera`
  // with every geom in its id colour and counts the pixels showing a geom with geom_mask[id] != 0
  // (mask sized ngeom). No text, picture-in-picture or decorations; the flags are restored after.
  int CountGeomPixels(const mjData* data, const mjvCamera& camera,
                      const std::vector<char>& geom_mask);

 private:
  const mjModel* model_;
  RenderOptions options_;
  Overlay overlay_;
  std::string text_left_, text_right_;
  std::optional<mjvCamera> pip_;
  OffscreenContext context_;  // Declared before the MuJoCo objects: destroyed after them.
  mjvScene scene_;
  mjrContext gl_context_;
  mjvOption vis_options_;
  mjrRect viewport_;
  std::vector<unsigned char> bottom_up_;  // mjr_readPixels output before the row flip.
};

// Renders `frames` frames of `model` (in keyframe 0 if it has one, else qpos0) from `camera` after
// a short warm-up and returns frames per second of wall time: scene update, render, read-back and
// row flip, no encoding. If `camera` tracks a body the model lacks, the free camera is used, so
// that any model can be benchmarked. Wall time: other load on the machine lowers the figure.
double BenchRender(const mjModel* model, const RenderOptions& options, int frames,
                   const CameraSpec& camera = {});

}  // namespace hmp::sim
