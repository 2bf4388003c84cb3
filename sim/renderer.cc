#include "sim/renderer.h"

#include <chrono>
#include <cstring>
#include <memory>

namespace hmp::sim {
namespace {

// Lists the names of objects of `type` (for error messages that tell the fix).
std::string NameList(const mjModel* m, int type, int count) {
  std::string names;
  int listed = 0;
  for (int i = 0; i < count; ++i) {
    const char* name = mj_id2name(m, type, i);
    if (name == nullptr || name[0] == '\0') continue;
    if (listed == 20) {
      names += ", ...";
      break;
    }
    names += (listed ? ", " : "") + std::string("'") + name + "'";
    ++listed;
  }
  return names.empty() ? "none" : names;
}

}  // namespace

CameraSpec CameraSpec::Tracking(const std::string& body) {
  CameraSpec spec;
  spec.mode = CameraMode::kTracking;
  spec.target = body;
  return spec;
}

CameraSpec CameraSpec::Fixed(const std::string& camera_name) {
  CameraSpec spec;
  spec.mode = CameraMode::kFixed;
  spec.target = camera_name;
  return spec;
}

CameraSpec CameraSpec::Free() {
  CameraSpec spec;
  spec.mode = CameraMode::kFree;
  spec.target.clear();
  return spec;
}

CameraSpec CameraSpec::Follow(bool picture_in_picture) {
  CameraSpec spec;
  spec.mode = CameraMode::kFollow;
  spec.picture_in_picture = picture_in_picture;
  return spec;
}

CameraSpec CameraSpec::Parse(const std::string& text) {
  if (text.empty() || text == "track") return Tracking();
  if (text == "follow") return Follow(false);
  if (text == "follow:pip") return Follow(true);
  if (text.rfind("track:", 0) == 0) return Tracking(text.substr(6));
  if (text == "free") return Free();
  return Fixed(text);
}

Renderer::Renderer(const mjModel* model, const RenderOptions& options)
    : model_(model), options_(options), context_() {
  if (model_ == nullptr) throw RenderError("Renderer: model is null");
  if (options_.width <= 0 || options_.height <= 0) {
    throw RenderError("Renderer: image size " + std::to_string(options_.width) + "x" +
                      std::to_string(options_.height) + " must be positive");
  }
  if (options_.shadow_size < 1 || options_.multisamples < 0 || options_.max_geoms < 1) {
    throw RenderError("Renderer: shadow_size must be >= 1, multisamples >= 0, max_geoms >= 1");
  }

  mjv_defaultScene(&scene_);
  mjr_defaultContext(&gl_context_);
  mjv_defaultOption(&vis_options_);
  mjv_makeScene(model_, &scene_, options_.max_geoms);

  // The render-buffer settings are read only by mjr_makeContext; a shallow struct copy (sharing
  // the model's arrays, read-only) carries them without touching the caller's model.
  mjModel visual = *model_;
  visual.vis.global.offwidth = options_.width;
  visual.vis.global.offheight = options_.height;
  visual.vis.quality.shadowsize = options_.shadow_size;
  visual.vis.quality.offsamples = options_.multisamples;
  try {
    // mju_error inside MuJoCo throws if the process installed a throwing handler (sim does).
    mjr_makeContext(&visual, &gl_context_, mjFONTSCALE_100);
  } catch (...) {
    mjr_freeContext(&gl_context_);
    mjv_freeScene(&scene_);
    throw;
  }

  mjr_setBuffer(mjFB_OFFSCREEN, &gl_context_);
  if (gl_context_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&gl_context_);
    mjv_freeScene(&scene_);
    throw RenderError("Renderer: MuJoCo could not select its off-screen framebuffer (" +
                      context_.Description() + ")");
  }
  viewport_ = mjr_maxViewport(&gl_context_);
  if (viewport_.width < options_.width || viewport_.height < options_.height) {
    const std::string got =
        std::to_string(viewport_.width) + "x" + std::to_string(viewport_.height);
    mjr_freeContext(&gl_context_);
    mjv_freeScene(&scene_);
    throw RenderError("Renderer: off-screen buffer is " + got + ", smaller than the requested " +
                      std::to_string(options_.width) + "x" + std::to_string(options_.height) +
                      " (GL_MAX_RENDERBUFFER_SIZE?)");
  }
  viewport_.left = 0;
  viewport_.bottom = 0;
  viewport_.width = options_.width;
  viewport_.height = options_.height;

  scene_.flags[mjRND_SHADOW] = options_.shadows ? 1 : 0;
  scene_.flags[mjRND_REFLECTION] = options_.reflections ? 1 : 0;
  scene_.flags[mjRND_SKYBOX] = options_.skybox ? 1 : 0;
  bottom_up_.resize(static_cast<size_t>(options_.width) * options_.height * 3);
}

Renderer::~Renderer() {
  // mjr_freeContext deletes GL objects, which needs this context current.
  try {
    context_.MakeCurrent();
  } catch (...) {
  }
  mjr_freeContext(&gl_context_);
  mjv_freeScene(&scene_);
}

mjvCamera Renderer::MakeCamera(const CameraSpec& spec) const {
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  switch (spec.mode) {
    case CameraMode::kTracking: {
      const int body = mj_name2id(model_, mjOBJ_BODY, spec.target.c_str());
      if (body < 0) {
        throw RenderError("Renderer: no body named '" + spec.target +
                          "' to track; bodies: " + NameList(model_, mjOBJ_BODY, model_->nbody) +
                          " (or use --camera free / a camera name)");
      }
      camera.type = mjCAMERA_TRACKING;
      camera.trackbodyid = body;
      camera.distance = spec.distance;
      camera.azimuth = spec.azimuth_deg;
      camera.elevation = spec.elevation_deg;
      break;
    }
    case CameraMode::kFixed: {
      const int id = mj_name2id(model_, mjOBJ_CAMERA, spec.target.c_str());
      if (id < 0) {
        throw RenderError(
            "Renderer: no camera named '" + spec.target + "' in the model; cameras: " +
            NameList(model_, mjOBJ_CAMERA, model_->ncam) + " (or use --camera track / free)");
      }
      camera.type = mjCAMERA_FIXED;
      camera.fixedcamid = id;
      break;
    }
    case CameraMode::kFollow: {  // the first frame's view before FollowCamera takes over
      const int body = mj_name2id(model_, mjOBJ_BODY, spec.target.c_str());
      camera.type = body >= 0 ? mjCAMERA_TRACKING : mjCAMERA_FREE;
      camera.trackbodyid = body;
      camera.distance = spec.distance;
      camera.azimuth = spec.azimuth_deg;
      camera.elevation = spec.elevation_deg;
      if (body < 0) mjv_defaultFreeCamera(model_, &camera);
      break;
    }
    case CameraMode::kFree:
      if (spec.free_default) {
        mjv_defaultFreeCamera(model_, &camera);
      } else {
        camera.type = mjCAMERA_FREE;
        for (int i = 0; i < 3; ++i) camera.lookat[i] = spec.lookat[i];
        camera.distance = spec.distance;
        camera.azimuth = spec.azimuth_deg;
        camera.elevation = spec.elevation_deg;
      }
      break;
  }
  return camera;
}

Image Renderer::Render(const mjData* data, const CameraSpec& spec) {
  return Render(data, MakeCamera(spec));
}

Image Renderer::Render(const mjData* data, const mjvCamera& camera) {
  Image image;
  Render(data, camera, &image);
  return image;
}

void Renderer::Render(const mjData* data, const mjvCamera& camera, Image* out) {
  if (data == nullptr || out == nullptr) throw RenderError("Renderer::Render: null argument");
  context_.MakeCurrent();
  // mjv_updateScene moves a tracking camera's lookat only part of the way to the body (a filter
  // meant for interactive viewers, frame-rate dependent). Starting at the target makes each frame
  // a function of the state alone. Work on a copy so the caller's camera stays put.
  mjvCamera cam = camera;
  if (cam.type == mjCAMERA_TRACKING && cam.trackbodyid >= 0 && cam.trackbodyid < model_->nbody) {
    for (int i = 0; i < 3; ++i) cam.lookat[i] = data->subtree_com[3 * cam.trackbodyid + i];
  }
  mjv_updateScene(model_, const_cast<mjData*>(data), &vis_options_, nullptr, &cam, mjCAT_ALL,
                  &scene_);
  if (overlay_) overlay_(&scene_);
  mjr_render(viewport_, &scene_, &gl_context_);
  if (pip_) {
    mjvCamera pip = *pip_;
    if (pip.type == mjCAMERA_TRACKING && pip.trackbodyid >= 0 && pip.trackbodyid < model_->nbody) {
      for (int i = 0; i < 3; ++i) pip.lookat[i] = data->subtree_com[3 * pip.trackbodyid + i];
    }
    const int w = options_.width / 3, h = options_.height / 3, border = 2;
    const mjrRect frame = {options_.width - w - 2 * border, options_.height - h - 2 * border,
                           w + 2 * border, h + 2 * border};
    const mjrRect inset = {frame.left + border, frame.bottom + border, w, h};
    mjr_rectangle(frame, 1.0f, 1.0f, 1.0f, 1.0f);
    mjv_updateScene(model_, const_cast<mjData*>(data), &vis_options_, nullptr, &pip, mjCAT_ALL,
                    &scene_);
    if (overlay_) overlay_(&scene_);
    // No shadows in the inset: the shadow pass costs the same whatever the viewport's size.
    const mjtByte shadows = scene_.flags[mjRND_SHADOW];
    scene_.flags[mjRND_SHADOW] = 0;
    mjr_render(inset, &scene_, &gl_context_);
    scene_.flags[mjRND_SHADOW] = shadows;
  }
  if (!text_left_.empty() || !text_right_.empty()) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport_, text_left_.c_str(),
                text_right_.c_str(), &gl_context_);
  }
  mjr_readPixels(bottom_up_.data(), nullptr, viewport_, &gl_context_);

  if (out->width != options_.width || out->height != options_.height ||
      out->rgb.size() != bottom_up_.size()) {
    *out = Image(options_.width, options_.height);
  }
  // OpenGL rows start at the bottom; images and video start at the top.
  const size_t stride = out->stride();
  for (int y = 0; y < out->height; ++y) {
    std::memcpy(out->Row(y), bottom_up_.data() + stride * (out->height - 1 - y), stride);
  }
}

int Renderer::CountGeomPixels(const mjData* data, const mjvCamera& camera,
                              const std::vector<char>& geom_mask) {
  if (data == nullptr) throw RenderError("Renderer::CountGeomPixels: null data");
  if (static_cast<int>(geom_mask.size()) != model_->ngeom) {
    throw RenderError("Renderer::CountGeomPixels: mask has " + std::to_string(geom_mask.size()) +
                      " entries, the model " + std::to_string(model_->ngeom) + " geoms");
  }
  context_.MakeCurrent();
  mjvCamera cam = camera;
  if (cam.type == mjCAMERA_TRACKING && cam.trackbodyid >= 0 && cam.trackbodyid < model_->nbody) {
    for (int i = 0; i < 3; ++i) cam.lookat[i] = data->subtree_com[3 * cam.trackbodyid + i];
  }
  const mjtByte saved_segment = scene_.flags[mjRND_SEGMENT];
  const mjtByte saved_id = scene_.flags[mjRND_IDCOLOR];
  const mjtByte saved_shadow = scene_.flags[mjRND_SHADOW];
  const mjtByte saved_skybox = scene_.flags[mjRND_SKYBOX];
  scene_.flags[mjRND_SEGMENT] = 1;
  scene_.flags[mjRND_IDCOLOR] = 1;
  scene_.flags[mjRND_SHADOW] = 0;
  scene_.flags[mjRND_SKYBOX] = 0;
  mjv_updateScene(model_, const_cast<mjData*>(data), &vis_options_, nullptr, &cam, mjCAT_ALL,
                  &scene_);
  mjr_render(viewport_, &scene_, &gl_context_);
  mjr_readPixels(bottom_up_.data(), nullptr, viewport_, &gl_context_);
  scene_.flags[mjRND_SEGMENT] = saved_segment;
  scene_.flags[mjRND_IDCOLOR] = saved_id;
  scene_.flags[mjRND_SHADOW] = saved_shadow;
  scene_.flags[mjRND_SKYBOX] = saved_skybox;
  // In MuJoCo 2.2.2 a geom's segid is its index in the scene; IDCOLOR paints segid + 1 as
  // r + 256 g + 65536 b, the background stays 0.
  std::vector<char> scene_mask(scene_.ngeom, 0);
  for (int i = 0; i < scene_.ngeom; ++i) {
    const mjvGeom& g = scene_.geoms[i];
    if (g.objtype == mjOBJ_GEOM && g.objid >= 0 && g.objid < model_->ngeom) {
      scene_mask[i] = geom_mask[g.objid];
    }
  }
  int count = 0;
  for (size_t p = 0; p + 2 < bottom_up_.size(); p += 3) {
    const int id = bottom_up_[p] + 256 * bottom_up_[p + 1] + 65536 * bottom_up_[p + 2];
    if (id <= 0) continue;
    const int seg = id - 1;
    if (seg < static_cast<int>(scene_mask.size()) && scene_mask[seg]) ++count;
  }
  return count;
}

double BenchRender(const mjModel* model, const RenderOptions& options, int frames,
                   const CameraSpec& camera) {
  if (model == nullptr) throw RenderError("BenchRender: model is null");
  if (frames < 1) throw RenderError("BenchRender: frames must be >= 1");
  std::unique_ptr<mjData, void (*)(mjData*)> data(mj_makeData(model), mj_deleteData);
  if (!data) throw RenderError("BenchRender: mj_makeData failed");
  if (model->nkey > 0) mj_resetDataKeyframe(model, data.get(), 0);  // E.g. the robot standing.
  mj_forward(model, data.get());

  Renderer renderer(model, options);
  CameraSpec spec = camera;
  if (spec.mode == CameraMode::kTracking &&
      mj_name2id(model, mjOBJ_BODY, spec.target.c_str()) < 0) {
    spec = CameraSpec::Free();
  }
  const mjvCamera cam = renderer.MakeCamera(spec);
  Image image;
  // Warm-up: the first frames compile shaders in llvmpipe and upload textures.
  for (int i = 0; i < 3; ++i) renderer.Render(data.get(), cam, &image);

  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) renderer.Render(data.get(), cam, &image);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return seconds > 0 ? frames / seconds : 0.0;
}

}  // namespace hmp::sim
