#pragma once
// Helpers shared by the render tests: a small world built from a string (floor plane, skybox,
// light, boxes, a body named "torso", a fixed camera) and output paths.

#include <mujoco/mujoco.h>

#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "sim/image_io.h"

namespace hmp::sim::testing {

inline constexpr char kRenderTestXml[] = R"(
<mujoco model="render_test">
  <visual><headlight ambient="0.3 0.3 0.3" diffuse="0.4 0.4 0.4"/></visual>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.4 0.6 0.8" rgb2="0.1 0.15 0.2"
             width="128" height="128"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.55 0.45 0.3" rgb2="0.45 0.35 0.25"
             width="128" height="128"/>
    <material name="floor" texture="grid" texrepeat="8 8"/>
  </asset>
  <worldbody>
    <light name="sun" pos="0 0 6" dir="-0.3 0.2 -1" directional="true" castshadow="true"/>
    <geom name="floor" type="plane" size="20 20 0.1" material="floor"/>
    <geom name="box1" type="box" pos="2 1 0.25" size="0.25 0.25 0.25" rgba="0.8 0.2 0.2 1"/>
    <geom name="box2" type="box" pos="-1.5 2 0.4" size="0.3 0.3 0.4" rgba="0.2 0.7 0.2 1"/>
    <geom name="box3" type="box" pos="1 -2 0.15" size="0.5 0.2 0.15" rgba="0.2 0.3 0.8 1"/>
    <camera name="overview" pos="5 -5 4" xyaxes="1 1 0 -0.4 0.4 0.8"/>
    <body name="torso" pos="0 0 1.0">
      <freejoint/>
      <geom type="box" size="0.15 0.2 0.3" rgba="0.9 0.9 0.9 1"/>
      <geom type="capsule" fromto="0 0.12 -0.3 0 0.12 -0.95" size="0.06" rgba="0.7 0.7 0.7 1"/>
      <geom type="capsule" fromto="0 -0.12 -0.3 0 -0.12 -0.95" size="0.06" rgba="0.7 0.7 0.7 1"/>
      <geom type="sphere" pos="0 0 0.45" size="0.12" rgba="0.3 0.3 0.3 1"/>
    </body>
  </worldbody>
</mujoco>
)";

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using Model = std::unique_ptr<mjModel, ModelDeleter>;
using Data = std::unique_ptr<mjData, DataDeleter>;

// Compiles MJCF text through MuJoCo's virtual file system (no temporary files).
inline Model LoadModelFromXmlString(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB: keep it off the stack.
  mj_defaultVFS(vfs.get());
  const char* name = "render_test.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("mj_makeEmptyFileVFS failed");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml.data(), xml.size());
  char error[1024] = "";
  Model model(mj_loadXML(name, vfs.get(), error, sizeof(error)));
  mj_deleteVFS(vfs.get());
  if (!model) throw std::runtime_error(std::string("render test model: ") + error);
  return model;
}

inline Model LoadModelFromFile(const std::string& path) {
  char error[1024] = "";
  Model model(mj_loadXML(path.c_str(), nullptr, error, sizeof(error)));
  if (!model) throw std::runtime_error("cannot load " + path + ": " + error);
  return model;
}

// A fresh folder for one test's files under the build tree.
inline std::string OutputDir(const std::string& test_name) {
  const std::filesystem::path dir =
      std::filesystem::path(HMP_BINARY_DIR) / "test_output" / "render" / test_name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// Mean and variance of the luma of rows [row_begin, row_end).
struct RowStats {
  double mean_r = 0, mean_g = 0, mean_b = 0, mean_luma = 0, luma_variance = 0;
};
inline RowStats ComputeRowStats(const Image& image, int row_begin, int row_end) {
  RowStats s;
  double sum2 = 0;
  long n = 0;
  for (int y = row_begin; y < row_end; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.Pixel(x, y);
      const double luma = 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
      s.mean_r += p[0];
      s.mean_g += p[1];
      s.mean_b += p[2];
      s.mean_luma += luma;
      sum2 += luma * luma;
      ++n;
    }
  }
  if (n == 0) return s;
  s.mean_r /= n;
  s.mean_g /= n;
  s.mean_b /= n;
  s.mean_luma /= n;
  s.luma_variance = sum2 / n - s.mean_luma * s.mean_luma;
  return s;
}

}  // namespace hmp::sim::testing
