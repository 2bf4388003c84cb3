#include "planner/kinematics/inverse_kinematics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace hmp::planner {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;
constexpr double kViolationWeight = 1e6;  // limit excess dominates any seed distance

double WrapPi(double a) { return a - kTwoPi * std::floor((a + M_PI) / kTwoPi); }

struct LimbLimits {
  LimbJoints lower, upper;
};

LimbLimits Limits(const RobotModel& model, Limb limb) {
  LimbLimits l;
  for (int j = 0; j < kJointsPerLimb; ++j) {
    l.lower[j] = model.lower(LimbIndex(limb) * kJointsPerLimb + j);
    l.upper[j] = model.upper(LimbIndex(limb) * kJointsPerLimb + j);
  }
  return l;
}

double Excess(double q, double lo, double hi) { return std::max({0.0, lo - q, q - hi}); }

// Of the 2*pi-equivalent values of angle a, the one inside [lo, hi], else the least violating.
double BestRepresentative(double a, double lo, double hi) {
  a = WrapPi(a);
  double best = a, best_excess = Excess(a, lo, hi);
  for (double c : {a - kTwoPi, a + kTwoPi}) {
    const double e = Excess(c, lo, hi);
    if (e < best_excess) best = c, best_excess = e;
  }
  return best;
}

Eigen::Vector3d FrameOffset(const LimbChain& chain, EndFrame frame) {
  return frame == EndFrame::kSole ? chain.sole_offset : chain.hook_offset;
}

Eigen::Matrix3d Ry(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

// R = Rz(a) Rx(b) Ry(c), b in [-pi/2, pi/2] (the hip roll range is far inside it).
Eigen::Vector3d EulerZXY(const Eigen::Matrix3d& r) {
  const double b = std::asin(std::clamp(r(2, 1), -1.0, 1.0));
  return Eigen::Vector3d(std::atan2(-r(0, 1), r(1, 1)), b, std::atan2(-r(2, 0), r(2, 2)));
}

// R = Ry(a) Rx(b) Rz(c), b in [-pi/2, pi/2] (the ankle roll range is far inside it).
Eigen::Vector3d EulerYXZ(const Eigen::Matrix3d& r) {
  const double b = std::asin(std::clamp(-r(1, 2), -1.0, 1.0));
  return Eigen::Vector3d(std::atan2(r(0, 2), r(2, 2)), b, std::atan2(r(1, 0), r(1, 1)));
}

// The smallest rotation taking unit vector a onto unit vector b (any half turn if opposite).
Eigen::Matrix3d MinimalRotation(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d axis = a.cross(b);
  const double s = axis.norm(), c = a.dot(b);
  if (s > 1e-12) return Eigen::AngleAxisd(std::atan2(s, c), axis / s).toRotationMatrix();
  if (c > 0) return Eigen::Matrix3d::Identity();
  Eigen::Vector3d perp = a.cross(Eigen::Vector3d::UnitX());
  if (perp.norm() < 1e-6) perp = a.cross(Eigen::Vector3d::UnitY());
  return Eigen::AngleAxisd(M_PI, perp.normalized()).toRotationMatrix();
}

// The closed form for one knee branch: hip and ankle angles for any swivel angle.
class SwivelFamily {
 public:
  SwivelFamily(const LimbChain& chain, const LimbLimits& limits, const Eigen::Vector3d& d,
               double knee, const Eigen::Matrix3d& target_rotation, const LimbJoints& seed)
      : limits_(limits), knee_(knee), target_(target_rotation), seed_(seed) {
    const Eigen::Vector3d v(-chain.lower_length * std::sin(knee), 0.0,
                            -chain.upper_length - chain.lower_length * std::cos(knee));
    axis_ = d.normalized();
    r0_ = MinimalRotation(v.normalized(), axis_);
  }

  LimbJoints Joints(double phi) const {
    const Eigen::Matrix3d hip = Eigen::AngleAxisd(phi, axis_).toRotationMatrix() * r0_;
    const Eigen::Vector3d h = EulerZXY(hip);
    const Eigen::Vector3d a = EulerYXZ((hip * Ry(knee_)).transpose() * target_);
    LimbJoints q;
    q << h[0], h[1], BestRepresentative(h[2], limits_.lower[2], limits_.upper[2]), knee_,
        BestRepresentative(a[0], limits_.lower[4], limits_.upper[4]), a[1], a[2];
    return q;
  }

  double Violation(const LimbJoints& q) const {
    double v = 0.0;
    for (int j = 0; j < kJointsPerLimb; ++j) v += Excess(q[j], limits_.lower[j], limits_.upper[j]);
    return v;
  }

  double Cost(double phi) const {
    const LimbJoints q = Joints(phi);
    return kViolationWeight * Violation(q) + (q - seed_).squaredNorm();
  }

  // The swivel angle whose hip rotation is closest to the seed's.
  double SeedSwivel() const {
    const Eigen::Matrix3d seed_hip = (Eigen::AngleAxisd(seed_[0], Eigen::Vector3d::UnitZ()) *
                                      Eigen::AngleAxisd(seed_[1], Eigen::Vector3d::UnitX()) *
                                      Eigen::AngleAxisd(seed_[2], Eigen::Vector3d::UnitY()))
                                         .toRotationMatrix();
    const Eigen::Matrix3d m = seed_hip * r0_.transpose();
    const Eigen::Vector3d vee(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1));
    return std::atan2(axis_.dot(vee), m.trace() - axis_.dot(m * axis_));
  }

 private:
  LimbLimits limits_;
  double knee_;
  Eigen::Matrix3d target_;
  LimbJoints seed_;
  Eigen::Vector3d axis_;
  Eigen::Matrix3d r0_;
};

// Minimises family.Cost over phi: from the seed's own swivel when that is within limits (the
// common, fast case), else from the best of a full sweep; then golden section around it.
double ChooseSwivel(const SwivelFamily& family, int samples) {
  double best = family.SeedSwivel(), best_cost = family.Cost(best);
  const double step = kTwoPi / std::max(samples, 1);
  if (family.Violation(family.Joints(best)) > 0.0) {
    for (int i = 0; i < samples; ++i) {
      const double phi = -M_PI + i * step;
      const double c = family.Cost(phi);
      if (c < best_cost) best = phi, best_cost = c;
    }
  }
  constexpr double kGolden = 0.6180339887498949;
  double lo = best - step, hi = best + step;
  double x1 = hi - kGolden * (hi - lo), x2 = lo + kGolden * (hi - lo);
  double f1 = family.Cost(x1), f2 = family.Cost(x2);
  for (int i = 0; i < 40; ++i) {
    if (f1 < f2) {
      hi = x2, x2 = x1, f2 = f1, x1 = hi - kGolden * (hi - lo), f1 = family.Cost(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2, x2 = lo + kGolden * (hi - lo), f2 = family.Cost(x2);
    }
  }
  const double refined = f1 < f2 ? x1 : x2;
  return std::min(f1, f2) < best_cost ? refined : best;
}

LimbJoints Clamp(const LimbJoints& q, const LimbLimits& l) {
  return q.cwiseMax(l.lower).cwiseMin(l.upper);
}

void FillPoseResidual(const RobotModel& model, Limb limb, const Eigen::Isometry3d& target,
                      EndFrame frame, IkResult* r) {
  const Eigen::Isometry3d got =
      frame == EndFrame::kSole ? LimbFk(model, limb, r->q) : LimbHookFk(model, limb, r->q);
  r->position_error = (got.translation() - target.translation()).norm();
  r->orientation_error = RotationDistance(got.linear(), target.linear());
}

// ---- Damped least squares for partial targets --------------------------------------------------

// Task: a point of the last link (offset) to a position, optionally the sole heading (yaw) in a
// reference frame. Residual and Jacobian in the torso frame.
struct PointYawTask {
  Eigen::Vector3d offset;
  Eigen::Vector3d target;
  bool use_yaw = false;
  double yaw = 0.0;
  Eigen::Matrix3d yaw_frame = Eigen::Matrix3d::Identity();
};

using TaskVector = Eigen::Matrix<double, 4, 1>;
using TaskJacobian = Eigen::Matrix<double, 4, kJointsPerLimb>;

double Heading(const Eigen::Matrix3d& yaw_frame, const Eigen::Matrix3d& r, Eigen::Vector3d* x) {
  *x = yaw_frame.transpose() * r.col(0);
  return std::atan2(x->y(), x->x());
}

void Evaluate(const RobotModel& model, Limb limb, const PointYawTask& task, const LimbJoints& q,
              TaskVector* e, TaskJacobian* jac) {
  std::array<Eigen::Isometry3d, kJointsPerLimb> frames;
  LimbFrames(model, limb, q, &frames);
  const Eigen::Isometry3d& tip = frames.back();
  const Eigen::Vector3d p = tip * task.offset;
  e->setZero();
  e->head<3>() = task.target - p;
  Eigen::Vector3d x;
  if (task.use_yaw) (*e)[3] = WrapPi(task.yaw - Heading(task.yaw_frame, tip.linear(), &x));
  if (!jac) return;
  jac->setZero();
  const LimbChain& chain = model.limb(limb);
  const double xy2 = std::max(x.head<2>().squaredNorm(), 1e-12);
  for (int j = 0; j < kJointsPerLimb; ++j) {
    const Eigen::Vector3d w = frames[j].linear() * model.links()[chain.links[j]].axis;
    jac->block<3, 1>(0, j) = w.cross(p - frames[j].translation());
    if (task.use_yaw) {
      const Eigen::Vector3d xd = (task.yaw_frame.transpose() * w).cross(x);
      (*jac)(3, j) = (x.x() * xd.y() - x.y() * xd.x()) / xy2;
    }
  }
}

double ErrorNorm(const TaskVector& e) { return e.norm(); }

bool Converged(const TaskVector& e, const IkOptions& o) {
  return e.head<3>().norm() < o.position_tolerance && std::abs(e[3]) < o.orientation_tolerance;
}

// One Levenberg-Marquardt run from q0. Returns the best q and its residual.
LimbJoints RunDls(const RobotModel& model, Limb limb, const PointYawTask& task,
                  const LimbLimits& limits, const LimbJoints& q0, const IkOptions& o,
                  int* iterations, TaskVector* residual) {
  LimbJoints q = Clamp(q0, limits);
  TaskVector e;
  TaskJacobian jac;
  Evaluate(model, limb, task, q, &e, &jac);
  double lambda = 1e-2;
  for (int it = 0; it < o.max_iterations && !Converged(e, o); ++it) {
    ++*iterations;
    bool improved = false;
    for (int attempt = 0; attempt < 10 && !improved; ++attempt) {
      TaskJacobian j_active = jac;
      LimbJoints dq = LimbJoints::Zero();
      // Two passes: joints whose step would push them further past a limit are frozen.
      // Fixed 4-row system (no allocation): a 3-D task has a zero fourth row and residual.
      for (int pass = 0; pass < 2; ++pass) {
        Eigen::Matrix4d a = j_active * j_active.transpose();
        a.diagonal().array() += lambda * lambda;
        dq = j_active.transpose() * a.ldlt().solve(e);
        bool changed = false;
        for (int k = 0; k < kJointsPerLimb; ++k) {
          const bool blocked =
              (q[k] <= limits.lower[k] && dq[k] < 0) || (q[k] >= limits.upper[k] && dq[k] > 0);
          if (blocked && !j_active.col(k).isZero()) j_active.col(k).setZero(), changed = true;
        }
        if (!changed) break;
      }
      const LimbJoints q_new = Clamp(q + dq, limits);
      TaskVector e_new;
      Evaluate(model, limb, task, q_new, &e_new, nullptr);
      if (ErrorNorm(e_new) < ErrorNorm(e)) {
        q = q_new;
        Evaluate(model, limb, task, q, &e, &jac);
        lambda = std::max(lambda * 0.3, 1e-9);
        improved = true;
      } else {
        lambda *= 5.0;
      }
    }
    if (!improved) break;  // stalled: a local minimum or a limit-blocked target
  }
  *residual = e;
  return q;
}

// Fixed nominal starts (deterministic restarts): mid-range with a bent knee, and mirrored swings.
std::vector<LimbJoints> NominalSeeds() {
  std::vector<LimbJoints> seeds(4);
  seeds[0] << 0, 0, -0.4, 0.8, -0.4, 0, 0;
  seeds[1] << 0, 0, -1.6, 1.2, -0.6, 0, 0;
  seeds[2] << 0.5, 0.3, -0.8, 1.5, 0.3, 0.2, 0.3;
  seeds[3] << -0.5, -0.3, 0.3, 0.6, -0.5, -0.2, -0.3;
  return seeds;
}

IkResult SolveDls(const RobotModel& model, Limb limb, const PointYawTask& task,
                  const LimbJoints& seed, const IkOptions& o) {
  const LimbChain& chain = model.limb(limb);
  const LimbLimits limits = Limits(model, limb);
  IkResult best;
  best.position_error = std::numeric_limits<double>::infinity();
  const double reach = chain.upper_length + chain.lower_length + task.offset.norm();
  const double distance = (task.target - chain.base).norm();
  const bool out_of_reach = distance > reach;

  static const std::vector<LimbJoints> kNominal = NominalSeeds();  // built once, no per-call alloc
  const int starts = 1 + std::min<int>(std::max(o.max_restarts, 0), kNominal.size());
  double best_norm = std::numeric_limits<double>::infinity();
  for (int i = 0; i < starts; ++i) {
    const LimbJoints& start = i == 0 ? seed : kNominal[i - 1];
    TaskVector e;
    const LimbJoints q = RunDls(model, limb, task, limits, start, o, &best.iterations, &e);
    if (e.norm() < best_norm) {
      best_norm = e.norm();
      best.q = q;
      best.position_error = e.head<3>().norm();
      best.orientation_error = std::abs(e[3]);
    }
    if (Converged(e, o) || out_of_reach) break;
  }
  if (best.position_error < o.position_tolerance &&
      best.orientation_error < o.orientation_tolerance) {
    best.status = IkStatus::kSuccess;
    best.message = "success";
  } else if (out_of_reach) {
    best.status = IkStatus::kOutOfReach;
    best.message = "target is " + std::to_string(distance) + " m from the limb base, reach is " +
                   std::to_string(reach) + " m";
  } else {
    bool at_limit = false;
    for (int k = 0; k < kJointsPerLimb; ++k) {
      at_limit |= best.q[k] <= limits.lower[k] + 1e-9 || best.q[k] >= limits.upper[k] - 1e-9;
    }
    best.status = at_limit ? IkStatus::kJointLimits : IkStatus::kNoConvergence;
    best.message = std::string(at_limit ? "stalled at a joint limit" : "no convergence") +
                   ", residual " + std::to_string(best.position_error) + " m / " +
                   std::to_string(best.orientation_error) + " rad";
  }
  return best;
}

}  // namespace

const char* ToString(IkStatus status) {
  switch (status) {
    case IkStatus::kSuccess:
      return "success";
    case IkStatus::kOutOfReach:
      return "out of reach";
    case IkStatus::kJointLimits:
      return "joint limits";
    case IkStatus::kNoConvergence:
      return "no convergence";
  }
  return "unknown";
}

double RotationDistance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

IkResult SolveLimbPose(const RobotModel& model, Limb limb, const Eigen::Isometry3d& target,
                       const LimbJoints& seed, const IkOptions& options, EndFrame frame) {
  const LimbChain& chain = model.limb(limb);
  const LimbLimits limits = Limits(model, limb);
  const double l1 = chain.upper_length, l2 = chain.lower_length;
  Eigen::Vector3d d =
      target.translation() - target.linear() * FrameOffset(chain, frame) - chain.base;
  IkResult result;
  const double distance = d.norm();
  const bool out_of_reach = distance > l1 + l2 + 1e-12;
  if (out_of_reach) d *= (l1 + l2) / distance;  // best effort: point the straight limb at it
  if (d.norm() < 1e-9) d = -1e-9 * Eigen::Vector3d::UnitZ();  // degenerate: target on the hip

  const double cos_knee =
      std::clamp((d.squaredNorm() - l1 * l1 - l2 * l2) / (2 * l1 * l2), -1.0, 1.0);
  const double knee = std::acos(cos_knee);
  double best_cost = std::numeric_limits<double>::infinity();
  // The knee's sign: the negative branch only exists within the knee's few degrees below zero.
  const int branches = knee > 0.0 && -knee >= limits.lower[3] ? 2 : 1;
  for (int b = 0; b < branches; ++b) {
    const double k = b == 0 ? knee : -knee;
    // A knee outside its range is clamped (the pose is then missed: kJointLimits below).
    const double kc = std::clamp(k, limits.lower[3], limits.upper[3]);
    const SwivelFamily family(chain, limits, d, kc, target.linear(), seed);
    const double phi =
        options.swivel ? *options.swivel : ChooseSwivel(family, options.swivel_samples);
    const double cost = family.Cost(phi) + kViolationWeight * std::abs(kc - k);
    if (cost < best_cost) best_cost = cost, result.q = family.Joints(phi);
  }
  result.q = Clamp(result.q, limits);
  FillPoseResidual(model, limb, target, frame, &result);
  const bool hit = result.position_error < options.position_tolerance &&
                   result.orientation_error < options.orientation_tolerance;
  if (out_of_reach) {
    result.status = IkStatus::kOutOfReach;
    result.message = "ankle/wrist centre " + std::to_string(distance) + " m from the limb base, " +
                     "reach " + std::to_string(l1 + l2) + " m";
  } else if (hit) {
    result.status = IkStatus::kSuccess;
    result.message = "success";
  } else {
    result.status = IkStatus::kJointLimits;
    result.message = "no in-limit solution, residual " + std::to_string(result.position_error) +
                     " m / " + std::to_string(result.orientation_error) + " rad";
  }
  return result;
}

IkResult SolveLimbPosition(const RobotModel& model, Limb limb, const Eigen::Vector3d& target,
                           const LimbJoints& seed, const IkOptions& options, EndFrame frame) {
  PointYawTask task;
  task.offset = FrameOffset(model.limb(limb), frame);
  task.target = target;
  return SolveDls(model, limb, task, seed, options);
}

IkResult SolveSolePositionYaw(const RobotModel& model, Limb limb, const Eigen::Vector3d& target,
                              double yaw, const LimbJoints& seed, const IkOptions& options,
                              const Eigen::Matrix3d& yaw_frame) {
  // Fast exact path first: the full pose with the asked heading and the seed's tilt (or flat).
  const Eigen::Matrix3d seed_in_frame = yaw_frame.transpose() * LimbFk(model, limb, seed).linear();
  Eigen::Vector3d x;
  const double seed_heading = Heading(Eigen::Matrix3d::Identity(), seed_in_frame, &x);
  const Eigen::Matrix3d seed_tilt =
      Eigen::AngleAxisd(-seed_heading, Eigen::Vector3d::UnitZ()).toRotationMatrix() * seed_in_frame;
  for (const Eigen::Matrix3d& tilt : {seed_tilt, Eigen::Matrix3d::Identity().eval()}) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = target;
    pose.linear() = yaw_frame * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * tilt;
    IkResult r = SolveLimbPose(model, limb, pose, seed, options);
    if (r.ok()) {
      r.orientation_error =
          std::abs(WrapPi(yaw - Heading(yaw_frame, LimbFk(model, limb, r.q).linear(), &x)));
      return r;
    }
  }
  // Otherwise the tilt is part of the search: damped least squares on the 4-D task.
  PointYawTask task;
  task.offset = model.limb(limb).sole_offset;
  task.target = target;
  task.use_yaw = true;
  task.yaw = yaw;
  task.yaw_frame = yaw_frame;
  IkResult dls = SolveDls(model, limb, task, seed, options);
  if (dls.ok() || dls.status == IkStatus::kOutOfReach) return dls;
  // DLS stalls in local minima at joint limits (~2% of random reachable targets): sweep the
  // sole tilt on a coarse grid with the exact pose solver; any in-limit hit is exact.
  const int dls_iterations = dls.iterations;
  for (int pitch_deg = -80; pitch_deg <= 80; pitch_deg += 20) {
    for (int roll_deg = -60; roll_deg <= 60; roll_deg += 20) {
      const Eigen::Matrix3d tilt =
          (Eigen::AngleAxisd(pitch_deg * M_PI / 180, Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(roll_deg * M_PI / 180, Eigen::Vector3d::UnitX()))
              .toRotationMatrix();
      // Re-level the heading: the tilt must not change the sole x axis' heading.
      const Eigen::Matrix3d level =
          Eigen::AngleAxisd(-Heading(Eigen::Matrix3d::Identity(), tilt, &x),
                            Eigen::Vector3d::UnitZ())
              .toRotationMatrix() *
          tilt;
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.translation() = target;
      pose.linear() = yaw_frame * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * level;
      IkResult r = SolveLimbPose(model, limb, pose, seed, options);
      if (r.ok()) {
        r.orientation_error =
            std::abs(WrapPi(yaw - Heading(yaw_frame, LimbFk(model, limb, r.q).linear(), &x)));
        r.iterations = dls_iterations;
        return r;
      }
    }
  }
  return dls;
}

WholeBodyIkResult SolveWholeBodyIk(const RobotModel& model, const Eigen::Isometry3d& root_pose,
                                   const std::vector<LimbTarget>& targets, const JointVector& seed,
                                   const IkOptions& options) {
  WholeBodyIkResult out;
  out.q = seed;
  const Eigen::Isometry3d world_to_torso = root_pose.inverse();
  for (const LimbTarget& t : targets) {
    const LimbJoints limb_seed = LimbSegment(seed, t.limb);
    const Eigen::Isometry3d local = world_to_torso * t.pose;
    IkResult r;
    switch (t.kind) {
      case LimbTarget::Kind::kSolePose:
        r = SolveLimbPose(model, t.limb, local, limb_seed, options);
        break;
      case LimbTarget::Kind::kHookPosition:
        r = SolveLimbPosition(model, t.limb, local.translation(), limb_seed, options);
        break;
      case LimbTarget::Kind::kSolePositionYaw:
        r = SolveSolePositionYaw(model, t.limb, local.translation(), t.yaw, limb_seed, options,
                                 world_to_torso.linear());
        break;
    }
    LimbSegment(out.q, t.limb) = r.q;
    if (!r.ok()) {
      if (out.status == IkStatus::kSuccess) out.status = r.status;
      out.message += std::string(out.message.empty() ? "" : "; ") + kLimbNames[LimbIndex(t.limb)] +
                     ": " + r.message;
    }
    out.limbs.push_back(std::move(r));
  }
  if (out.ok()) out.message = "success";
  return out;
}

}  // namespace hmp::planner
