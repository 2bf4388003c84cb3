#include "planner/fullbody/fullbody_representation.h"

#include <cmath>

namespace hmp::planner {
namespace {

constexpr const char* kAxisNames[3] = {"x", "y", "z"};

std::int32_t Bin(double value, double step) {
  return static_cast<std::int32_t>(std::lround(value / step));
}

// m: a sole this close to its target is on it (and this close to the vertical above it, over it).
constexpr double kAtTarget = 0.005;

// The balance's root variants, first valid taken: the root's height, a root step up or down
// (onto a higher or lower support the legs reach only so), leaned 0.25 rad forward from upright
// with them (the stair steps' lean: a trailing knee then stays off the riser it stands below),
// two steps.
constexpr std::pair<double, double> kBalanceRoots[] = {
    {0.0, 0.0}, {1.0, 0.0}, {-1.0, 0.0}, {0.0, 0.25}, {1.0, 0.25}, {-1.0, 0.25},
    {2.0, 0.0}, {-2.0, 0.0}, {2.0, 0.25}, {-2.0, 0.25}};

std::string Centimetres(double m) { return std::to_string(static_cast<int>(std::lround(m * 100))); }

}  // namespace

const char* ToString(FullBodyPrimitive p) {
  switch (p) {
    case FullBodyPrimitive::kJoint: return "joint";
    case FullBodyPrimitive::kEffector: return "effector";
    case FullBodyPrimitive::kRoot: return "root";
    case FullBodyPrimitive::kAdaptive: return "adaptive";
    case FullBodyPrimitive::kExperience: return "experience";
    case FullBodyPrimitive::kSnap: return "snap";
  }
  return "?";
}

FullBodyRepresentation::FullBodyRepresentation(const RobotModel& robot, const WorldModel& world,
                                               ValidityOptions validity, FullBodyOptions options)
    : robot_(robot), options_(std::move(options)), validity_(robot, world, validity),
      body_(robot), fk_(robot) {}

std::size_t FullBodyRepresentation::KeyHash::operator()(const Key& k) const {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the cells
  for (std::int32_t c : k.cells) h = (h ^ static_cast<std::uint32_t>(c)) * 1099511628211ull;
  h = (h ^ k.soles) * 1099511628211ull;
  h = (h ^ k.hooks) * 1099511628211ull;
  return static_cast<std::size_t>(h);
}

FullBodyRepresentation::Key FullBodyRepresentation::KeyOf(const FullBodyState& s) const {
  Key k;
  const RootPose r = ToRootPose(s.pose.root);
  k.cells[0] = Bin(r.x, options_.cell);
  k.cells[1] = Bin(r.y, options_.cell);
  k.cells[2] = Bin(r.z, options_.cell);
  k.cells[3] = Bin(r.roll, options_.angle_bin);
  k.cells[4] = Bin(r.pitch, options_.angle_bin);
  k.cells[5] = Bin(std::remainder(r.yaw, 2.0 * M_PI), options_.angle_bin);
  for (int j = 0; j < kNumLimbs * kJointsPerLimb; ++j) {
    k.cells[6 + j] = Bin(s.pose.q[j], options_.angle_bin);
  }
  for (int l = 0; l < kNumLimbs; ++l) {
    if (s.contacts.sole[l]) k.soles |= 1u << l;
    if (s.contacts.hook[l]) k.hooks |= 1u << l;
  }
  return k;
}

Eigen::Isometry3d FullBodyRepresentation::SoleOf(const FullBodyState& s, Limb limb) {
  ForwardKinematics(robot_, s.pose.root, s.pose.q, &fk_);
  return fk_.SolePose(limb);
}

std::array<Eigen::Isometry3d, 2> FullBodyRepresentation::BipedProjection(const FullBodyState& s) {
  ForwardKinematics(robot_, s.pose.root, s.pose.q, &fk_);
  return {fk_.SolePose(Limb::kLeftLeg), fk_.SolePose(Limb::kRightLeg)};
}

Eigen::Vector3d FullBodyRepresentation::Com(const FullBodyState& s) {
  ForwardKinematics(robot_, s.pose.root, s.pose.q, &fk_);
  return fk_.com;
}

IkResult FullBodyRepresentation::SolvePosition(Limb limb, const Eigen::Vector3d& hook_local,
                                               const LimbJoints& seed) const {
  return SolveLimbPosition(robot_, limb, hook_local, seed, {}, EndFrame::kHook);
}

std::optional<LimbJoints> FullBodyRepresentation::SolveSole(const FullBodyState& s, Limb limb,
                                                            const Eigen::Isometry3d& sole) const {
  const IkResult ik = SolveLimbPose(robot_, limb, s.pose.root.inverse() * sole,
                                    LimbSegment(s.pose.q, limb), {}, EndFrame::kSole);
  if (ik.status != IkStatus::kSuccess) return std::nullopt;
  return ik.q;
}

bool FullBodyRepresentation::HoldContacts(const FullBodyState& from, FullBodyState* to) const {
  return Hold(from, from.contacts, to);
}

bool FullBodyRepresentation::HoldShared(const FullBodyState& from, FullBodyState* to) const {
  return Hold(from, LimbContacts::Shared(from.contacts, to->contacts), to);
}

bool FullBodyRepresentation::Hold(const FullBodyState& from, const LimbContacts& held,
                                  FullBodyState* to) const {
  KinematicsData& fk = fk_;
  ForwardKinematics(robot_, from.pose.root, from.pose.q, &fk);
  for (int l = 0; l < kNumLimbs; ++l) {
    if (!held.InContact(l)) continue;
    const Limb limb = static_cast<Limb>(l);
    const bool hook = held.hook[l];
    const Eigen::Isometry3d pose = hook ? fk.HookPose(limb) : fk.SolePose(limb);
    const IkResult ik = SolveLimbPose(robot_, limb, to->pose.root.inverse() * pose,
                                      LimbSegment(to->pose.q, limb), {},
                                      hook ? EndFrame::kHook : EndFrame::kSole);
    if (ik.status != IkStatus::kSuccess) return false;
    LimbSegment(to->pose.q, limb) = ik.q;
  }
  return true;
}

std::optional<FullBodyMove> FullBodyRepresentation::Reach(const FullBodyState& from,
                                                          FullBodyState to, FullBodyPrimitive p,
                                                          double cost, std::string label,
                                                          std::string* why,
                                                          std::vector<BodyPose> via) {
  if (!HoldShared(from, &to)) {
    if (why) *why = label + ": a limb in contact does not reach its hold";
    return std::nullopt;
  }
  std::vector<FullBodyMove> out;
  std::vector<std::string> refused;
  if (!Offer(from, std::move(to), p, cost, std::move(label), &out, &refused, std::move(via))) {
    if (why && !refused.empty()) *why = refused.front();
    return std::nullopt;
  }
  return std::move(out.front());
}

double FullBodyRepresentation::MoveTime(const BodyPose& a, const BodyPose& b) const {
  const double travel = (a.root.translation() - b.root.translation()).norm() / options_.root_speed;
  const double turn =
      Eigen::AngleAxisd(a.root.linear().transpose() * b.root.linear()).angle() / options_.turn_speed;
  const double joints =
      (a.q.head<kNumLimbJoints>() - b.q.head<kNumLimbJoints>()).cwiseAbs().maxCoeff() /
      options_.joint_speed;
  return std::max({travel, turn, joints});
}

ValidityReport FullBodyRepresentation::Check(const FullBodyState& s) const {
  ValidityReport v = validity_.Check(s.pose, s.contacts);
  if (!v.ok || !tunnel_) return v;
  ForwardKinematics(robot_, s.pose.root, s.pose.q, &fk_);
  const double d = tunnel_->Distance(fk_.com.head<2>());
  if (d > tunnel_->radius()) {
    v.ok = false;
    v.message = "outside the tunnel: COM " + Centimetres(d) + " cm from the path (radius " +
                Centimetres(tunnel_->radius()) + " cm)";
  }
  return v;
}

bool FullBodyRepresentation::Offer(const FullBodyState& from, FullBodyState to,
                                   FullBodyPrimitive p, double cost, std::string label,
                                   std::vector<FullBodyMove>* out, std::vector<std::string>* why,
                                   std::vector<BodyPose> via) {
  // The move holds the contacts both ends share (a limb being loaded or released is free on the
  // way).
  const LimbContacts along = LimbContacts::Shared(from.contacts, to.contacts);
  ValidityReport v = Check(to);
  const BodyPose* before = &from.pose;
  for (std::size_t k = 0; v.ok && k <= via.size(); ++k) {
    const BodyPose& next = k < via.size() ? via[k] : to.pose;
    if (k < via.size()) v = Check({next, along});
    if (v.ok) v = validity_.CheckMotion(*before, next, along);
    before = &next;
  }
  if (!v.ok) {
    if (why) why->push_back(label + ": " + v.message);
    return false;
  }
  out->push_back({std::move(to), std::move(via), p, cost, std::move(label), {}});
  return true;
}

void FullBodyRepresentation::JointMoves(const FullBodyState& s, std::vector<FullBodyMove>* out,
                                        std::vector<std::string>* why) {
  for (int l = 0; l < kNumLimbs; ++l) {
    if (s.contacts.InContact(l)) continue;
    for (int j = 0; j < kJointsPerLimb; ++j) {
      const int index = l * kJointsPerLimb + j;
      for (const double sign : {1.0, -1.0}) {
        FullBodyState to = s;
        to.pose.q[index] += sign * options_.joint_step;
        if (to.pose.q[index] < robot_.lower(index) || to.pose.q[index] > robot_.upper(index)) {
          continue;  // at its limit: no move that way
        }
        Offer(s, std::move(to), FullBodyPrimitive::kJoint,
              options_.joint_step / options_.joint_speed,
              std::string(kLimbNames[l]) + " joint " + std::to_string(j) + (sign > 0 ? " +" : " -") +
                  "5 deg",
              out, why);
      }
    }
  }
}

void FullBodyRepresentation::EffectorMoves(const FullBodyState& s, std::vector<FullBodyMove>* out,
                                           std::vector<std::string>* why) {
  for (int l = 0; l < kNumLimbs; ++l) {
    if (s.contacts.InContact(l)) continue;
    const Limb limb = static_cast<Limb>(l);
    const Eigen::Isometry3d sole = SoleOf(s, limb);
    for (int axis = 0; axis < 3; ++axis) {
      for (const double sign : {1.0, -1.0}) {
        Eigen::Isometry3d target = sole;
        target.translation()[axis] += sign * options_.effector_step;
        const std::string label = std::string(kLimbNames[l]) + " sole " + kAxisNames[axis] +
                                  (sign > 0 ? " +" : " -") + "2.5 cm";
        const std::optional<LimbJoints> q = SolveSole(s, limb, target);
        if (!q) {
          if (why) why->push_back(label + ": out of reach");
          continue;
        }
        FullBodyState to = s;
        LimbSegment(to.pose.q, limb) = *q;
        Offer(s, std::move(to), FullBodyPrimitive::kEffector,
              options_.effector_step / options_.effector_speed, label, out, why);
      }
    }
  }
}

void FullBodyRepresentation::RootMoves(const FullBodyState& s, std::vector<FullBodyMove>* out,
                                       std::vector<std::string>* why) {
  auto offer = [&](const Eigen::Isometry3d& root, double cost, const std::string& label) {
    FullBodyState to = s;
    to.pose.root = root;
    if (!HoldContacts(s, &to)) {
      if (why) why->push_back(label + ": a limb in contact does not reach its hold");
      return;
    }
    Offer(s, std::move(to), FullBodyPrimitive::kRoot, cost, label, out, why);
  };
  for (int axis = 0; axis < 3; ++axis) {
    for (const double sign : {1.0, -1.0}) {
      Eigen::Isometry3d root = s.pose.root;
      root.translation()[axis] += sign * options_.root_step;
      offer(root, options_.root_step / options_.root_speed,
            std::string("root ") + kAxisNames[axis] + (sign > 0 ? " +" : " -") + "5 cm");
    }
  }
  for (const double turn : options_.root_turns) {
    for (const double sign : {1.0, -1.0}) {
      Eigen::Isometry3d root = s.pose.root;
      root.linear() = Eigen::AngleAxisd(sign * turn, Eigen::Vector3d::UnitZ()) * root.linear();
      offer(root, turn / options_.turn_speed,
            "root yaw " + std::string(sign > 0 ? "+" : "-") +
                std::to_string(turn * 180.0 / M_PI).substr(0, 5) + " deg");
    }
  }
}

std::optional<FullBodyRepresentation::ArmsMove> FullBodyRepresentation::CarryArms(
    const FullBodyState& s, const std::vector<Limb>& arms) const {
  // Into the carrying posture through the arms swung forward (straight from hanging, a plate
  // crosses the thigh beside it: planner/fullbody/quasi_static_stepping.cc).
  constexpr double kSwingForward = 0.6;  // rad of shoulder pitch
  ArmsMove m{s.pose, s.pose, 0.0};
  double swing = 0.0, carry = 0.0;
  for (Limb arm : arms) {
    const double side = arm == Limb::kLeftArm ? 1.0 : -1.0;
    const LimbJoints now = LimbSegment(s.pose.q, arm);
    LimbSegment(m.swung.q, arm)[2] -= kSwingForward;
    // Hook site 0.45 m ahead, 0.12 m from the middle, 0.30 m up in the torso frame (the stair
    // steps' and the dismount's carrying posture).
    const IkResult ik = SolvePosition(arm, Eigen::Vector3d(0.45, side * 0.12, 0.30), now);
    if (ik.status != IkStatus::kSuccess) return std::nullopt;
    LimbSegment(m.carried.q, arm) = ik.q;
    swing = std::max(swing, kSwingForward);
    carry = std::max(carry, (ik.q - LimbSegment(m.swung.q, arm)).cwiseAbs().maxCoeff());
  }
  m.time = (swing + carry) / options_.joint_speed;
  return m;
}

void FullBodyRepresentation::ArmPostureMoves(const FullBodyState& s,
                                             std::vector<FullBodyMove>* out,
                                             std::vector<std::string>* why) {
  for (Limb arm : {Limb::kLeftArm, Limb::kRightArm}) {
    const int l = LimbIndex(arm);
    if (s.contacts.InContact(l)) continue;
    const std::string name = kLimbNames[l];
    const LimbJoints now = LimbSegment(s.pose.q, arm);
    // Hanging as standing (the stand keyframe).
    const LimbJoints hanging = LimbSegment(body_.stand().q, arm);
    const double to_hanging = (hanging - now).cwiseAbs().maxCoeff();
    if (to_hanging >= options_.joint_step) {
      FullBodyState to = s;
      LimbSegment(to.pose.q, arm) = hanging;
      Offer(s, std::move(to), FullBodyPrimitive::kAdaptive, to_hanging / options_.joint_speed,
            name + " hanging", out, why);
    }
    const std::optional<ArmsMove> carry = CarryArms(s, {arm});
    if (!carry || (LimbSegment(carry->carried.q, arm) - now).cwiseAbs().maxCoeff() <
                      options_.joint_step) {
      continue;  // out of reach, or there already
    }
    FullBodyState to = s;
    to.pose = carry->carried;
    Offer(s, std::move(to), FullBodyPrimitive::kAdaptive, carry->time, name + " carried", out,
          why, {carry->swung});
  }
}

void FullBodyRepresentation::AdaptiveMoves(const FullBodyState& s, std::vector<FullBodyMove>* out,
                                           std::vector<std::string>* why) {
  ArmPostureMoves(s, out, why);
  for (const SoleTarget& t : targets_) {
    const int l = LimbIndex(t.limb);
    const std::string name = kLimbNames[l];
    const Eigen::Isometry3d sole = SoleOf(s, t.limb);
    const double off = (sole.translation() - t.sole.translation()).norm();
    if (s.contacts.InContact(l)) {
      if (off <= kAtTarget) continue;  // already there
      BalanceOver(s, l, out, why);
      // Released and lifted straight up off its face.
      Eigen::Isometry3d up = sole;
      up.translation().z() += options_.lift;
      const std::optional<LimbJoints> q = SolveSole(s, t.limb, up);
      if (!q) {
        if (why) why->push_back(name + " lift: out of reach");
        continue;
      }
      FullBodyState to = s;
      to.contacts.sole[l] = to.contacts.hook[l] = false;
      LimbSegment(to.pose.q, t.limb) = *q;
      Offer(s, std::move(to), FullBodyPrimitive::kAdaptive,
            options_.contact_time + options_.lift / options_.effector_speed, name + " lift", out,
            why);
      continue;
    }
    // Free: over the target, then set down onto it and loaded. Over it: near the vertical above
    // it, at any height (it goes straight down from there).
    const Eigen::Vector3d rel = sole.translation() - t.sole.translation();
    if (rel.head<2>().norm() <= kAtTarget && rel.z() > -kAtTarget) {
      const std::string label = name + " down onto its target";
      const std::optional<LimbJoints> q = SolveSole(s, t.limb, t.sole);
      if (!q) {
        if (why) why->push_back(label + ": out of reach");
        continue;
      }
      FullBodyState to = s;
      LimbSegment(to.pose.q, t.limb) = *q;
      to.contacts.sole[l] = true;
      Offer(s, std::move(to), FullBodyPrimitive::kAdaptive,
            rel.z() / options_.effector_speed + options_.contact_time, label, out, why);
      continue;
    }
    CarryOver(s, t, out, why);
  }
}

void FullBodyRepresentation::CarryOver(const FullBodyState& s, const SoleTarget& t,
                                       std::vector<FullBodyMove>* out,
                                       std::vector<std::string>* why) {
  const std::string label = std::string(kLimbNames[LimbIndex(t.limb)]) + " over its target";
  const Eigen::Isometry3d sole = SoleOf(s, t.limb);
  const double from_z = sole.translation().z();
  const double low = std::max(from_z, t.sole.translation().z() + options_.lift);
  std::string first_problem;
  for (int rise = 0; rise < kCarryHeights; ++rise) {
    const double height = low + rise * options_.lift;
    std::vector<BodyPose> via;
    double travel = 0.0;
    if (height > from_z + 1e-3) {  // straight up first
      Eigen::Isometry3d up = sole;
      up.translation().z() = height;
      const std::optional<LimbJoints> q = SolveSole(s, t.limb, up);
      if (!q) break;  // higher is out of reach too
      BodyPose p = s.pose;
      LimbSegment(p.q, t.limb) = *q;
      via.push_back(p);
      travel += height - from_z;
    }
    Eigen::Isometry3d over = t.sole;
    over.translation().z() = height;
    FullBodyState seed = s;
    if (!via.empty()) seed.pose = via.back();
    const std::optional<LimbJoints> q = SolveSole(seed, t.limb, over);
    if (!q) break;
    FullBodyState to = s;
    LimbSegment(to.pose.q, t.limb) = *q;
    travel += (over.translation() - (via.empty() ? sole.translation()
                                                  : Eigen::Vector3d(sole.translation().x(),
                                                                    sole.translation().y(), height)))
                  .norm();
    std::vector<std::string> refused;
    if (Offer(s, std::move(to), FullBodyPrimitive::kAdaptive, travel / options_.effector_speed,
              label + " at " + Centimetres(height) + " cm", out, &refused, std::move(via))) {
      return;  // the lowest clear carry
    }
    if (first_problem.empty() && !refused.empty()) first_problem = refused.front();
  }
  if (why) why->push_back(first_problem.empty() ? label + ": out of reach" : first_problem);
}

void FullBodyRepresentation::BalanceOver(const FullBodyState& s, int limb,
                                          std::vector<FullBodyMove>* out,
                                          std::vector<std::string>* why) {
  LimbContacts others = s.contacts;
  others.sole[limb] = others.hook[limb] = false;
  const double margin = validity_.options().stability_margin;
  if (validity_.StabilityMargin(s.pose, others) >= margin) return;  // they carry it already
  // The COM over the middle of the other supports (their sole and hook points).
  ForwardKinematics(robot_, s.pose.root, s.pose.q, &fk_);
  Eigen::Vector2d middle = Eigen::Vector2d::Zero();
  int n = 0;
  for (int l = 0; l < kNumLimbs; ++l) {
    if (others.sole[l]) middle += fk_.SolePose(static_cast<Limb>(l)).translation().head<2>();
    if (others.hook[l]) middle += fk_.HookPose(static_cast<Limb>(l)).translation().head<2>();
    n += others.InContact(l);
  }
  const std::string label = std::string(kLimbNames[limb]) + ": the body over the other supports";
  if (n == 0) return;
  middle /= n;
  const Eigen::Vector2d com = fk_.com.head<2>();
  // Not all the way, on the side the COM comes from (the stance leg then bends least): 3 cm short
  // of the middle (1.5 cm more than the stability margin inside a sole), and 1 cm short (a swing
  // leg carried forward then still leaves the COM inside). Each the first valid variant.
  for (const double reach : {0.03, 0.01}) {
    Eigen::Vector2d goal = middle;
    const double far = (com - middle).norm();
    if (far > reach) goal += (com - middle) * (reach / far);
    BalanceTo(s, goal, reach == 0.03 ? label : label + " (1 cm from their middle)", out, why);
  }
}

void FullBodyRepresentation::BalanceTo(const FullBodyState& s, const Eigen::Vector2d& com_goal,
                                       const std::string& label, std::vector<FullBodyMove>* out,
                                       std::vector<std::string>* why) {
  const Eigen::Vector2d com = Com(s).head<2>();
  // The arms as they are, else (a hand in the way of the shift) first carried in front of the
  // chest; at the root's height, else a root step up or down (onto a higher or lower support the
  // legs reach only so), else two: the first that is valid.
  std::vector<Limb> free_arms;
  for (Limb arm : {Limb::kLeftArm, Limb::kRightArm}) {
    if (!s.contacts.InContact(LimbIndex(arm))) free_arms.push_back(arm);
  }
  std::string first_problem;
  for (const bool carry_arms : {false, true}) {
    FullBodyState from = s;
    std::vector<BodyPose> via;
    double arms_time = 0.0;
    if (carry_arms) {
      const std::optional<ArmsMove> carried = CarryArms(s, free_arms);
      if (free_arms.empty() || !carried) break;
      from.pose = carried->carried;
      via = {carried->swung, carried->carried};
      arms_time = carried->time;
    }
    for (const auto& [dz, lean] : kBalanceRoots) {
      Eigen::Isometry3d root = from.pose.root;
      root.translation().z() += dz * options_.root_step;
      if (lean != 0.0) {  // upright but for the lean (pitch) at the torso's heading
        root.linear() = PoseFromRpy(Eigen::Vector3d::Zero(), 0.0, lean, HeadingOf(root.linear()))
                            .linear();
      }
      const auto solve = [&](const Eigen::Isometry3d& r) -> std::optional<JointVector> {
        FullBodyState moved = from;
        moved.pose.root = r;
        if (!HoldContacts(from, &moved)) return std::nullopt;
        return moved.pose.q;
      };
      const std::optional<BodyPose> balanced = body_.Balance(root, com_goal, solve);
      if (!balanced) {
        if (first_problem.empty()) {
          first_problem = label + ": a limb in contact does not reach its hold";
        }
        continue;
      }
      FullBodyState to = s;
      to.pose = *balanced;
      const double travel = std::hypot(
          (com_goal - com).norm(), (balanced->root.translation() - s.pose.root.translation()).z());
      std::vector<std::string> refused;
      if (Offer(s, std::move(to), FullBodyPrimitive::kAdaptive,
                arms_time + travel / options_.root_speed,
                carry_arms ? label + ", the arms carried" : label, out, &refused, via)) {
        return;
      }
      if (first_problem.empty() && !refused.empty()) first_problem = refused.front();
    }
  }
  if (why) why->push_back(first_problem);
}

std::vector<FullBodyMove> FullBodyRepresentation::Moves(const FullBodyState& s,
                                                        std::vector<std::string>* why_not) {
  std::vector<FullBodyMove> out;
  if (options_.adaptive) AdaptiveMoves(s, &out, why_not);
  if (options_.roots) RootMoves(s, &out, why_not);
  if (options_.effectors) EffectorMoves(s, &out, why_not);
  if (options_.joints) JointMoves(s, &out, why_not);
  return out;
}

double FullBodyRepresentation::Heuristic(const FullBodyState& s) {
  double h = 0.0;
  for (const SoleTarget& t : targets_) {
    const int l = LimbIndex(t.limb);
    const Eigen::Isometry3d sole = SoleOf(s, t.limb);
    const double off = (sole.translation() - t.sole.translation()).norm();
    if (s.contacts.InContact(l) && off <= kAtTarget) continue;
    h += off / options_.effector_speed + options_.contact_time;
    if (!s.contacts.InContact(l)) continue;
    h += options_.contact_time + LiftShortfall(s, l) / options_.root_speed;
  }
  return h;
}

double FullBodyRepresentation::LiftShortfall(const FullBodyState& s, int limb) const {
  LimbContacts others = s.contacts;
  others.sole[limb] = others.hook[limb] = false;
  const double short_of =
      validity_.options().stability_margin - validity_.StabilityMargin(s.pose, others);
  return std::max(0.0, short_of);
}

bool FullBodyRepresentation::AtTargets(const FullBodyState& s, double tolerance) {
  for (const SoleTarget& t : targets_) {
    const int l = LimbIndex(t.limb);
    if (!s.contacts.sole[l]) return false;
    if ((SoleOf(s, t.limb).translation() - t.sole.translation()).norm() > tolerance) return false;
  }
  return true;
}

}  // namespace hmp::planner
