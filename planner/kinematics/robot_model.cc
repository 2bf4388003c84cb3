#include "planner/kinematics/robot_model.h"

#include <urdf_parser/urdf_parser.h>

#include <functional>
#include <map>
#include <stdexcept>

namespace hmp::planner {
namespace {

Eigen::Isometry3d ToIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("RobotModel::LoadUrdf(" + path + "): " + what);
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The generator writes each MJCF capsule as "<name>_cyl" + spheres "<name>_a"/"<name>_b" (their
// exact union). Merging them back gives one FCL capsule per MJCF geom: fewer objects, cheaper
// queries, and collision reports that use the MJCF geom names.
std::vector<CollisionGeometry> MergeCapsules(std::vector<CollisionGeometry> in) {
  std::vector<CollisionGeometry> out;
  std::vector<bool> used(in.size(), false);
  for (size_t i = 0; i < in.size(); ++i) {
    const CollisionGeometry& cyl = in[i];
    if (cyl.type != GeometryType::kCylinder || !EndsWith(cyl.name, "_cyl")) continue;
    const std::string base = cyl.name.substr(0, cyl.name.size() - 4);
    const Eigen::Vector3d axis = cyl.pose.linear().col(2);
    const double r = cyl.size.x(), half = 0.5 * cyl.size.y();
    int found = 0;
    std::vector<size_t> ends;
    for (size_t j = 0; j < in.size(); ++j) {
      const CollisionGeometry& s = in[j];
      if (s.type != GeometryType::kSphere || std::abs(s.size.x() - r) > 1e-12) continue;
      if (s.name != base + "_a" && s.name != base + "_b") continue;
      const Eigen::Vector3d d = s.pose.translation() - cyl.pose.translation();
      if ((d - half * axis).norm() < 1e-9 || (d + half * axis).norm() < 1e-9) {
        ++found;
        ends.push_back(j);
      }
    }
    if (found != 2) continue;
    CollisionGeometry cap = cyl;
    cap.name = base;
    cap.type = GeometryType::kCapsule;
    out.push_back(cap);
    used[i] = used[ends[0]] = used[ends[1]] = true;
  }
  for (size_t i = 0; i < in.size(); ++i) {
    if (!used[i]) out.push_back(in[i]);
  }
  return out;
}

std::vector<CollisionGeometry> ReadCollisions(const std::string& path, const urdf::Link& link,
                                              int link_index) {
  std::vector<CollisionGeometry> geoms;
  for (const auto& c : link.collision_array) {
    if (!c || !c->geometry) continue;
    CollisionGeometry g;
    g.name = c->name.empty() ? link.name + "_collision" : c->name;
    g.link = link_index;
    g.pose = ToIsometry(c->origin);
    switch (c->geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*c->geometry);
        g.type = GeometryType::kBox;
        g.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
        break;
      }
      case urdf::Geometry::SPHERE:
        g.type = GeometryType::kSphere;
        g.size.x() = static_cast<const urdf::Sphere&>(*c->geometry).radius;
        break;
      case urdf::Geometry::CYLINDER: {
        const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
        g.type = GeometryType::kCylinder;
        g.size = Eigen::Vector3d(cy.radius, cy.length, 0.0);
        break;
      }
      default:
        Fail(path, "link '" + link.name + "' collision '" + g.name +
                       "': only box, sphere and cylinder are supported (no meshes)");
    }
    geoms.push_back(g);
  }
  return MergeCapsules(std::move(geoms));
}

}  // namespace

std::string ActuatedJointName(int actuated_index) {
  if (actuated_index < kNumLimbJoints) return LimbJointName(actuated_index);
  return kHeadJointNames[actuated_index - kNumLimbJoints];
}

RobotModel RobotModel::LoadUrdf(const std::string& path) {
  urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDFFile(path);
  if (!urdf_model) Fail(path, "urdfdom could not read or parse the file (does it exist?)");
  urdf::LinkConstSharedPtr root = urdf_model->getRoot();
  if (!root) Fail(path, "no root link");

  RobotModel model;
  model.source_path_ = path;
  // Depth-first from the root: every parent precedes its children.
  std::function<void(const urdf::Link&, int)> visit = [&](const urdf::Link& l, int parent) {
    const int index = static_cast<int>(model.links_.size());
    LinkInfo info;
    info.name = l.name;
    info.parent = parent;
    if (const auto& j = l.parent_joint) {
      info.joint_name = j->name;
      info.joint_origin = ToIsometry(j->parent_to_joint_origin_transform);
      if (j->type == urdf::Joint::REVOLUTE) {
        info.joint_type = JointType::kRevolute;
        info.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z).normalized();
        if (!j->limits) Fail(path, "joint '" + j->name + "' has no <limit>");
        info.lower = j->limits->lower;
        info.upper = j->limits->upper;
        info.velocity = j->limits->velocity;
        info.effort = j->limits->effort;
      } else if (j->type != urdf::Joint::FIXED) {
        Fail(path, "joint '" + j->name + "': only revolute and fixed joints are supported");
      }
    }
    if (const auto& in = l.inertial) {
      const Eigen::Isometry3d frame = ToIsometry(in->origin);
      Eigen::Matrix3d inertia;
      inertia << in->ixx, in->ixy, in->ixz, in->ixy, in->iyy, in->iyz, in->ixz, in->iyz, in->izz;
      info.mass = in->mass;
      info.com = frame.translation();
      info.inertia = frame.linear() * inertia * frame.linear().transpose();
    }
    for (CollisionGeometry& g : ReadCollisions(path, l, index)) {
      info.geometries.push_back(static_cast<int>(model.geometries_.size()));
      model.geometries_.push_back(std::move(g));
    }
    model.total_mass_ += info.mass;
    model.links_.push_back(std::move(info));
    for (const auto& child : l.child_links) visit(*child, index);
  };
  visit(*root, -1);
  if (model.links_[0].name != kRootBodyName) {
    Fail(path, "root link is '" + model.links_[0].name + "', expected '" + kRootBodyName + "'");
  }
  model.BuildActuatedMap();
  model.BuildLimbChains();
  return model;
}

int RobotModel::LinkIndex(const std::string& name) const {
  for (int i = 0; i < num_links(); ++i) {
    if (links_[i].name == name) return i;
  }
  return -1;
}

void RobotModel::BuildActuatedMap() {
  std::map<std::string, int> by_joint;
  for (int i = 0; i < num_links(); ++i) {
    if (links_[i].joint_type == JointType::kRevolute) by_joint[links_[i].joint_name] = i;
  }
  if (static_cast<int>(by_joint.size()) != kNumActuatedJoints) {
    Fail(source_path_, "found " + std::to_string(by_joint.size()) + " revolute joints, expected " +
                           std::to_string(kNumActuatedJoints) + " (robot_layout.h)");
  }
  for (int a = 0; a < kNumActuatedJoints; ++a) {
    const std::string name = ActuatedJointName(a);
    auto it = by_joint.find(name);
    if (it == by_joint.end()) Fail(source_path_, "joint '" + name + "' (robot_layout.h) missing");
    actuated_links_[a] = it->second;
    links_[it->second].actuated_index = a;
  }
}

void RobotModel::BuildLimbChains() {
  // The analytic IK relies on this exact structure; check it rather than assume it.
  static const std::array<Eigen::Vector3d, kJointsPerLimb> kAxes = {
      Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
      Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX(),
      Eigen::Vector3d::UnitZ()};
  for (int l = 0; l < kNumLimbs; ++l) {
    const Limb limb = static_cast<Limb>(l);
    LimbChain& chain = limbs_[l];
    for (int j = 0; j < kJointsPerLimb; ++j) {
      const int link = ActuatedLink(l * kJointsPerLimb + j);
      const LinkInfo& info = links_[link];
      const int expected_parent = j == 0 ? 0 : chain.links[j - 1];
      const std::string where = "joint '" + info.joint_name + "': ";
      if (info.parent != expected_parent) Fail(source_path_, where + "unexpected parent link");
      if ((info.axis - kAxes[j]).norm() > 1e-12) Fail(source_path_, where + "unexpected axis");
      if (!info.joint_origin.linear().isIdentity(1e-12)) {
        Fail(source_path_, where + "origin must have rpy 0 0 0 (S-R-S IK)");
      }
      const Eigen::Vector3d p = info.joint_origin.translation();
      const bool at_centre = j != 3 && j != 4;
      if (j > 0 && at_centre && p.norm() > 1e-12) {
        Fail(source_path_, where + "the 3 hip and 3 ankle axes must intersect");
      }
      if (!at_centre && (p.head<2>().norm() > 1e-12 || p.z() >= 0.0)) {
        Fail(source_path_, where + "knee/ankle offset must be along -z");
      }
      chain.links[j] = link;
    }
    chain.base = links_[chain.links[0]].joint_origin.translation();
    chain.upper_length = -links_[chain.links[3]].joint_origin.translation().z();
    chain.lower_length = -links_[chain.links[4]].joint_origin.translation().z();
    chain.sole_link = LinkIndex(SoleSiteName(limb));
    chain.hook_link = LinkIndex(HookSiteName(limb));
    for (int site : {chain.sole_link, chain.hook_link}) {
      if (site < 0 || links_[site].parent != chain.links[6] ||
          links_[site].joint_type != JointType::kFixed ||
          !links_[site].joint_origin.linear().isIdentity(1e-12)) {
        Fail(source_path_, std::string("limb '") + kLimbNames[l] +
                               "': sole/hook frames must be fixed, unrotated children of the "
                               "last limb link");
      }
    }
    chain.sole_offset = links_[chain.sole_link].joint_origin.translation();
    chain.hook_offset = links_[chain.hook_link].joint_origin.translation();
  }
}

}  // namespace hmp::planner
