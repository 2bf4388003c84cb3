#include "sim/world_loader.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

namespace hmp::sim {
namespace {

using planner::SemanticClass;
using planner::Shape;
using planner::ShapeType;

std::string GeomLabel(const mjModel* m, int g) {
  std::ostringstream out;
  const char* name = mj_id2name(m, mjOBJ_GEOM, g);
  if (name != nullptr && name[0] != '\0') {
    out << "geom '" << name << "'";
  } else {
    out << "geom #" << g << " (unnamed)";
  }
  const char* body = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]);
  out << " on body '" << (body != nullptr ? body : "world") << "'";
  return out.str();
}

// The geom's name, or a stable stand-in for unnamed geoms.
std::string GeomName(const mjModel* m, int g) {
  const char* name = mj_id2name(m, mjOBJ_GEOM, g);
  if (name != nullptr && name[0] != '\0') return name;
  return "geom_" + std::to_string(g);
}

std::optional<ShapeType> ToShapeType(int mj_type) {
  switch (mj_type) {
    case mjGEOM_PLANE:
      return ShapeType::kPlane;
    case mjGEOM_BOX:
      return ShapeType::kBox;
    case mjGEOM_CYLINDER:
      return ShapeType::kCylinder;
    case mjGEOM_CAPSULE:
      return ShapeType::kCapsule;
    case mjGEOM_SPHERE:
      return ShapeType::kSphere;
    default:
      return std::nullopt;
  }
}

[[noreturn]] void Fail(const mjModel* m, int g, const std::string& what) {
  throw WorldLoadError(GeomLabel(m, g) + ": " + what);
}

planner::Surface MakeSurface(const mjModel* m, int g, const Shape& shape, SemanticClass semantic) {
  const auto footprint = planner::UprightFootprint(shape);
  if (!footprint) {
    const bool support = semantic == SemanticClass::kSupport;
    const bool type_ok =
        shape.type == ShapeType::kBox || (support && shape.type == ShapeType::kPlane);
    Fail(m, g,
         std::string("class ") + planner::SemanticClassName(semantic) + " needs an upright box" +
             (support ? " or an upward-facing plane" : "") + " (rotated about z only), got a " +
             (type_ok ? "tilted " : "") + planner::ShapeTypeName(shape.type));
  }
  planner::Surface surface;
  surface.name = GeomName(m, g);
  surface.area = footprint->area;
  surface.top_z = footprint->z_max;
  surface.shape = shape;
  return surface;
}

}  // namespace

planner::WorldModel LoadWorldModel(const mjModel* m, const WorldLoadOptions& options) {
  if (m == nullptr) throw WorldLoadError("LoadWorldModel: model is null");

  int robot_root = -1;
  if (!options.robot_root_body.empty()) {
    const int body = mj_name2id(m, mjOBJ_BODY, options.robot_root_body.c_str());
    if (body >= 0) robot_root = m->body_rootid[body];
  }
  auto is_robot = [&](int g) {
    return robot_root > 0 && m->body_rootid[m->geom_bodyid[g]] == robot_root;
  };

  // World poses from forward kinematics, so geoms on static child bodies are placed correctly.
  std::unique_ptr<mjData, decltype(&mj_deleteData)> data(mj_makeData(m), &mj_deleteData);
  if (!data) throw WorldLoadError("LoadWorldModel: mj_makeData failed (out of memory?)");
  mj_kinematics(m, data.get());

  planner::WorldModel world;
  for (int g = 0; g < m->ngeom; ++g) {
    if (is_robot(g)) continue;
    const bool collidable = m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0;
    if (m->nuser_geom < 1) {
      if (!collidable) continue;
      throw WorldLoadError(GeomLabel(m, g) +
                           ": the model has no geom user data, so no semantic classes; worlds "
                           "must set <size nuser_geom=\"1\"/> and use the classes of "
                           "worlds/common/world_common.xml");
    }
    const double user = m->geom_user[g * m->nuser_geom];
    const int code = static_cast<int>(std::lround(user));
    if (code == planner::kNoSemanticCode && user == 0.0) {
      if (!collidable) continue;  // decoration
      Fail(m, g,
           "collidable world geom without a semantic class (user code 0): the planner would not "
           "see it; give it class obstacle (or another class), or contype=conaffinity=0");
    }
    const auto semantic = planner::SemanticClassFromCode(code);
    if (!semantic || static_cast<double>(code) != user) {
      std::ostringstream msg;
      msg << "unknown semantic code " << user
          << " in user[0]; known: support=1 stair=2 rung=3 handrail=4 crawl_zone=5 obstacle=6";
      Fail(m, g, msg.str());
    }
    const auto type = ToShapeType(m->geom_type[g]);
    if (!type) {
      Fail(m, g,
           std::string("class ") + planner::SemanticClassName(*semantic) +
               ": unsupported geom type " + std::to_string(m->geom_type[g]) +
               " (use plane, box, cylinder, capsule or sphere)");
    }

    Shape shape;
    shape.type = *type;
    shape.position = Eigen::Map<const Eigen::Vector3d>(data->geom_xpos + 3 * g);
    shape.rotation =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data->geom_xmat + 9 * g);
    shape.size = Eigen::Map<const Eigen::Vector3d>(m->geom_size + 3 * g);
    if (shape.type == ShapeType::kPlane) shape.size.z() = 0.0;  // z is only MuJoCo's grid spacing

    const std::string name = GeomName(m, g);
    switch (*semantic) {
      case SemanticClass::kSupport:
        world.supports.push_back(MakeSurface(m, g, shape, *semantic));
        break;
      case SemanticClass::kStair:
        if (shape.type != ShapeType::kBox) Fail(m, g, "class stair needs a box (a solid step)");
        world.stair_treads.push_back(MakeSurface(m, g, shape, *semantic));
        break;
      case SemanticClass::kRung:
      case SemanticClass::kHandrail: {
        const auto bar = planner::BarFromShape(name, shape);
        if (!bar) {
          Fail(m, g,
               std::string("class ") + planner::SemanticClassName(*semantic) +
                   " needs a cylinder or capsule (hooks cradle round bars), got a " +
                   planner::ShapeTypeName(shape.type));
        }
        (*semantic == SemanticClass::kRung ? world.rungs : world.handrails).push_back(*bar);
        break;
      }
      case SemanticClass::kCrawlZone: {
        if (collidable) {
          Fail(m, g, "class crawl_zone is semantic only: it needs contype=0 conaffinity=0");
        }
        const auto footprint = planner::UprightFootprint(shape);
        if (!footprint || shape.type != ShapeType::kBox) {
          Fail(m, g,
               std::string("class crawl_zone needs an upright box, got a ") +
                   planner::ShapeTypeName(shape.type));
        }
        world.crawl_zones.push_back({name, footprint->area, footprint->z_min, footprint->z_max});
        break;
      }
      case SemanticClass::kObstacle:
        if (shape.type == ShapeType::kPlane) {
          Fail(m, g, "class obstacle needs a box, cylinder, capsule or sphere, not a plane");
        }
        world.obstacles.push_back({name, shape});
        break;
    }
    if (*semantic != SemanticClass::kCrawlZone && collidable) {
      world.collision_geometry.push_back({name, *semantic, shape});
    }
  }

  std::stable_sort(world.stair_treads.begin(), world.stair_treads.end(),
                   [](const planner::Surface& l, const planner::Surface& r) {
                     return l.top_z != r.top_z ? l.top_z < r.top_z : l.name < r.name;
                   });

  for (int s = 0; s < m->nsite; ++s) {
    const char* site = mj_id2name(m, mjOBJ_SITE, s);
    if (site == nullptr || std::string(site).rfind("goal_", 0) != 0) continue;
    world.goals[site] = Eigen::Map<const Eigen::Vector3d>(data->site_xpos + 3 * s);
  }
  for (const std::string& goal : options.required_goals) {
    if (world.goals.count(goal) == 0) {
      std::string known;
      for (const auto& [name, unused] : world.goals) known += (known.empty() ? "" : ", ") + name;
      throw WorldLoadError("world has no goal site '" + goal +
                           "' (found: " + (known.empty() ? "none" : known) +
                           "); add <site name=\"" + goal + "\" pos=\"x y z\"/> to the worldbody");
    }
  }
  return world;
}

}  // namespace hmp::sim
