#include "planner/fullbody/ladder_mounting.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace hmp::planner {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

constexpr int kLegs[2] = {0, 1};
constexpr int kArms[2] = {2, 3};

bool IsLeg(int l) { return l == LimbIndex(Limb::kLeftLeg) || l == LimbIndex(Limb::kRightLeg); }
// +1 for the left limbs, -1 for the right ones.
double SideOf(int l) {
  return l == LimbIndex(Limb::kLeftLeg) || l == LimbIndex(Limb::kLeftArm) ? 1.0 : -1.0;
}

Vector3d Horizontal(Vector3d v) {
  v.z() = 0.0;
  return v.norm() < 1e-9 ? Vector3d::UnitX() : Vector3d(v.normalized());
}

// Horizontal direction the hooks face (the ladder controller's Forward).
Vector3d Forward(const LadderGrasp& g) {
  Vector3d f = Vector3d::Zero();
  for (const auto& t : g.targets) f += t.orientation * Vector3d::UnitX();
  return Horizontal(f);
}

// A frame whose x axis is `facing` (horizontal) and z is up.
Matrix3d Facing(const Vector3d& facing) {
  const Vector3d x = Horizontal(facing);
  Matrix3d r;
  r.col(0) = x;
  r.col(1) = Vector3d::UnitZ().cross(x);
  r.col(2) = Vector3d::UnitZ();
  return r;
}

RootPose Upright(const Vector3d& p, const Vector3d& facing) {
  RootPose r;
  r.x = p.x();
  r.y = p.y();
  r.z = p.z();
  r.yaw = std::atan2(facing.y(), facing.x());
  return r;
}

Isometry3d PoseOf(const RootPose& r) { return MakePose(r.Position(), r.Orientation()); }

Vector3d Direction(const Bar& b) {
  const Vector3d d = b.b - b.a;
  return d.norm() < 1e-9 ? Vector3d::UnitX() : Vector3d(d.normalized());
}

const Bar* NearestBar(const std::vector<Bar>& bars, const Vector3d& p, double within) {
  const Bar* best = nullptr;
  double best_d = within;
  for (const Bar& b : bars) {
    const double d = b.DistanceToAxis(p);
    if (d <= best_d) {
      best_d = d;
      best = &b;
    }
  }
  return best;
}

bool Upright(const Bar& b) { return std::abs(Direction(b).z()) > 0.7; }

// The ladder a rung belongs to: the world's rungs over the same horizontal axis (within 5 cm),
// lowest first (as planner/reps/ladder_representation.cc groups them).
std::vector<Bar> LadderOf(const WorldModel& world, const Bar& rung) {
  std::vector<Bar> out;
  for (const Bar& b : world.RungsSortedByHeight()) {
    const bool same = ((b.a - rung.a).head<2>().norm() < 0.05 &&
                       (b.b - rung.b).head<2>().norm() < 0.05) ||
                      ((b.a - rung.b).head<2>().norm() < 0.05 &&
                       (b.b - rung.a).head<2>().norm() < 0.05);
    if (same) out.push_back(b);
  }
  return out;
}

// The point of a rung `offset` from its middle along `left` (kept on the rung).
Vector3d OnRung(const Bar& rung, const Vector3d& left, double offset) {
  const double half = 0.5 * rung.Length() - 0.03;
  const double s = std::clamp(offset, -half, half);
  Vector3d along = Direction(rung);
  if (along.dot(left) < 0) along = -along;
  return rung.Midpoint() + s * along;
}

using LadderFrame = LadderMounting::Frame;

LadderFrame FrameOf(const Bar& rung, const Vector3d& facing) {
  LadderFrame f;
  Vector3d n = Horizontal(Vector3d::UnitZ().cross(Direction(rung)));
  if (n.dot(facing) < 0) n = -n;
  f.forward = n;
  f.left = Vector3d::UnitZ().cross(n);
  return f;
}

struct TorsoSearch {
  std::optional<RootPose> nominal;  // stated torso pose to start from; unset: the rule
  double max_toward = 0.0;          // m, the torso may come this much nearer the ladder
};

}  // namespace

// --- the grasp builder: the fixture's `add`, made of the world's features --------------------

class LadderMounting::Builder {
 public:
  Builder(LadderMounting& m, const LadderGrasp& from, const LadderFrame& frame)
      : m_(m), frame_(frame), last_(from) {
    for (int l = 0; l < kNumLimbs; ++l) {
      pos[l] = from.targets[l].position;
      hooked[l] = from.hooked[l];
      base[l] = Facing(frame.forward);
      fixed[l] = std::nullopt;
    }
  }

  std::array<Vector3d, kNumLimbs> pos;
  std::array<bool, kNumLimbs> hooked;
  // How each hook sits on its bar before the tilt about the bar.
  std::array<Matrix3d, kNumLimbs> base;
  // Orientations that are not searched (a sole flat on the platform, a free hand).
  std::array<std::optional<Quaterniond>, kNumLimbs> fixed;

  // Adds a grasp from the current targets. False (and `failure()`) if no torso pose and hook
  // orientations make it reachable and valid.
  bool Add(const std::string& label, const TorsoSearch& search = {}) {
    // Hooks level, tilted or turned first; rolled about their own axis only where that fails
    // (a side rail along the climb, reached forward).
    std::string first;
    for (bool roll : {false, true}) {
      if (AddWith(label, search, roll)) return true;
      if (first.empty()) first = failure_;
    }
    failure_ = first;
    return false;
  }

  const std::vector<LadderGrasp>& grasps() const { return grasps_; }
  const std::vector<std::string>& labels() const { return labels_; }
  const LadderGrasp& last() const { return last_; }
  const std::string& failure() const { return failure_; }

 private:
  bool AddWith(const std::string& label, const TorsoSearch& search, bool roll) {
    LadderGrasp g;
    for (int l = 0; l < kNumLimbs; ++l) g.targets[l].position = pos[l];
    g.hooked = hooked;
    const LadderMountingOptions& o = m_.options_;
    // The torso the hook orientations are chosen for.
    Isometry3d torso;
    if (search.nominal) {
      torso = PoseOf(*search.nominal);
    } else {
      Vector3d mean = Vector3d::Zero();
      for (const Vector3d& p : pos) mean += p / kNumLimbs;
      torso = PoseOf(Upright(mean - o.torso_back * frame_.forward + o.torso_up * Vector3d::UnitZ(),
                             frame_.forward));
    }
    bool moved = false;
    for (int l = 0; l < kNumLimbs; ++l) {
      if (fixed[l]) {
        g.targets[l].orientation = *fixed[l];
        continue;
      }
      // A limb that stays keeps its hook as it is.
      if ((last_.targets[l].position - pos[l]).norm() < 1e-9) {
        g.targets[l].orientation = last_.targets[l].orientation;
        continue;
      }
      moved = true;
      const auto orientation = HookOrientation(l, pos[l], base[l], torso, roll);
      if (!orientation) {
        failure_ = label + ": no hook orientation of " + kLimbNames[l] + " at (" +
                   Vec(pos[l]) + ") that the limb reaches from the torso at (" +
                   Vec(torso.translation()) + ")";
        return false;
      }
      g.targets[l].orientation = *orientation;
    }
    if (roll && !moved) return false;  // nothing to roll: the first try said it all
    // The torso: the controller's rule if it reaches with margin and is valid, else the search.
    std::optional<RootPose> nominal = search.nominal;
    if (!nominal) {
      const Isometry3d rule = m_.TorsoPoseFor(g);
      if (ReachesAll(rule, g, o.torso_margin)) {
        const ValidityReport v = Valid(g, rule);
        if (v.ok) {
          Push(label, g);
          return true;
        }
        spdlog::debug("ladder tracking: {}: the controller's torso rule: {}", label, v.message);
      }
      nominal = ToRootPose(rule);
    }
    double min_z = -std::numeric_limits<double>::infinity();
    for (const LadderGrasp* k : {&last_, &g}) {
      min_z = std::max(min_z, std::min(k->targets[0].position.z(), k->targets[1].position.z()) +
                                  o.torso_over_feet);
    }
    std::string why;
    const auto t = SearchTorso(*nominal, g, min_z, search.max_toward, &why);
    if (!t) {
      failure_ = label + ": " + why;
      return false;
    }
    g.torso = *t;
    Push(label, g);
    return true;
  }

  static std::string Vec(const Vector3d& v) {
    std::ostringstream s;
    s.precision(3);
    s << std::fixed << v.x() << " " << v.y() << " " << v.z();
    return s.str();
  }

  void Push(const std::string& label, const LadderGrasp& g) {
    grasps_.push_back(g);
    labels_.push_back(label);
    last_ = g;
  }

  static Isometry3d Target(const EndEffectorTarget& t) {
    return MakePose(t.position, t.orientation.normalized());
  }

  bool LimbReaches(int l, const Isometry3d& torso, const Isometry3d& target) const {
    return SolveLimbPose(m_.robot_, static_cast<Limb>(l), torso.inverse() * target,
                         LimbJoints::Zero(), {}, EndFrame::kHook)
        .ok();
  }

  // The fixture's search: level on the bar (or on its side), tilted about the bar by the smallest
  // angle that works, turned about the vertical only if no tilt does; rolled about the hook's
  // own axis (the toe, across the bar) only if no turn does. Tilt and roll keep the bar inside
  // the hook's mouth, clear of its plate; a turn brings the plate's edge across the bar.
  std::optional<Quaterniond> HookOrientation(int l, const Vector3d& p, const Matrix3d& b,
                                             const Isometry3d& torso, bool allow_roll) const {
    // The first that reaches and is clear; else the reaching one with the smallest turn, then
    // roll (the torso search may still find a pose from which it is clear: what collides there
    // may be another limb).
    std::optional<Quaterniond> reachable;
    double reachable_rank = std::numeric_limits<double>::infinity();
    for (double roll : {0.0, 0.3, -0.3, 0.6, -0.6}) {
      if (roll != 0.0 && !allow_roll) break;
      for (double turn : {0.0, 0.4, -0.4, 0.8, -0.8}) {
        for (double tilt : {0.0, 0.2, -0.2, 0.4, -0.4, 0.6, -0.6, 0.8, -0.8, 1.0, -1.0}) {
          const Matrix3d r = Eigen::AngleAxisd(turn, Vector3d::UnitZ()).toRotationMatrix() * b *
                             Eigen::AngleAxisd(tilt, Vector3d::UnitY()).toRotationMatrix() *
                             Eigen::AngleAxisd(roll, Vector3d::UnitX()).toRotationMatrix();
          if (!LimbReaches(l, torso, MakePose(p, Quaterniond(r)))) continue;
          // And clear of the world there (the hook's plate against its bar) and along the hook's
          // way there: the other limbs as they were.
          LadderGrasp probe = last_;
          probe.targets[l].position = p;
          probe.targets[l].orientation = Quaterniond(r);
          probe.hooked[l] = true;
          const ValidityReport end = m_.Check(probe, torso);
          const ValidityReport way = end.ok ? HookWayValid(probe, torso) : end;
          if (end.ok && way.ok) return Quaterniond(r);
          const double rank = 100.0 * std::abs(turn) + 10.0 * std::abs(roll) + std::abs(tilt);
          if (rank < reachable_rank - 1e-9) {
            reachable_rank = rank;
            reachable = Quaterniond(r);
          }
        }
      }
    }
    return reachable;
  }

  // Both the previous grasp's targets (the limbs that have not moved yet) and the new ones, from
  // the torso and from the torso moved by `margin` along the ladder's normal and down, twice up
  // (the controller's torso feedback commands the torso above where it should be by the servos'
  // sag).
  bool ReachesAll(const Isometry3d& torso, const LadderGrasp& g, double margin) const {
    const Vector3d f = frame_.forward, z = Vector3d::UnitZ();
    // The torso turns about the vertical as well when a hand lets go (the body swings about the
    // other hooks): that turn grows with the margin, to torso_yaw_margin at torso_margin.
    const double yaw = m_.options().torso_margin > 0.0
                           ? m_.options().torso_yaw_margin * margin / m_.options().torso_margin
                           : 0.0;
    const std::array<std::pair<Vector3d, double>, 7> moves = {{{Vector3d::Zero(), 0.0},
                                                               {margin * f, 0.0},
                                                               {-margin * f, 0.0},
                                                               {2 * margin * z, 0.0},
                                                               {-margin * z, 0.0},
                                                               {Vector3d::Zero(), yaw},
                                                               {Vector3d::Zero(), -yaw}}};
    for (const auto& [d, turn] : moves) {
      Isometry3d t = torso;
      t.translation() += d;
      t.linear() = Eigen::AngleAxisd(turn, z).toRotationMatrix() * t.linear();
      for (const LadderGrasp* k : {&last_, &g}) {
        for (int l = 0; l < kNumLimbs; ++l) {
          if (!LimbReaches(l, t, Target(k->targets[l]))) return false;
        }
      }
    }
    return true;
  }

  // Each limb that moves must be clear along the way the ladder controller takes its hook
  // (planner/kinematics/hook_way.h: lift off the old bar, move, seat from before-above the
  // target), reached from the torso, the hook's orientation turning as the controller turns it.
  // Seen in physics: a hand reaching for a rail over the platform with a valid end pose had its
  // forearm along the rail and the elbow on it on the way there; a hand hooking a stile from its
  // outside swept through the stile.
  ValidityReport HookWayValid(const LadderGrasp& g, const Isometry3d& torso) const {
    const LadderMountingOptions& o = m_.options_;
    const double clearance = o.hook_way.clearance;
    for (int l = 0; l < kNumLimbs; ++l) {
      if ((last_.targets[l].position - g.targets[l].position).norm() < 1e-9) continue;
      // The other limbs at their new targets, this one where it leaves from.
      LadderGrasp start = g;
      start.targets[l] = last_.targets[l];
      std::optional<BodyPose> pose = m_.PoseFor(start, torso);
      if (!pose) return {false, std::string("moving ") + kLimbNames[l] +
                                    ": a limb does not reach from the torso pose"};
      const Quaterniond from = last_.targets[l].orientation.normalized();
      const Quaterniond to = g.targets[l].orientation.normalized();
      const HookWay way = PlanHookWay(last_.targets[l].position, from, g.targets[l].position, to,
                                      g.hooked[l], Forward(g), true, o.hook_way);
      // The controller turns the hook by a fifth over the lift, the rest over the move.
      struct Leg {
        const char* name;
        std::vector<Vector3d> points;
        double u0, u1;
      };
      const std::array<Leg, 3> legs = {{{"lift", way.lift, 0.0, 0.2},
                                        {"move", way.move, 0.2, 1.0},
                                        {"seat", way.seat, 1.0, 1.0}}};
      for (std::size_t k = 0; k < legs.size(); ++k) {
        const std::vector<Vector3d> samples = SamplePolyline(legs[k].points, o.way_step);
        for (std::size_t i = 0; i < samples.size(); ++i) {
          if ((k == 0 && i == 0) || (k == 2 && i + 1 == samples.size())) continue;  // the ends
          const Vector3d& p = samples[i];
          const double s = samples.size() > 1 ? static_cast<double>(i) / (samples.size() - 1) : 1;
          const Quaterniond turn = from.slerp(legs[k].u0 + s * (legs[k].u1 - legs[k].u0), to);
          // Seeded from the last sample, as the controller seeds from its last command; out of
          // reach, the limb stays (the hook lags its way).
          const auto q = m_.SolveHook(l, torso, MakePose(p, turn),
                                      LimbSegment(pose->q, static_cast<Limb>(l)));
          if (q) LimbSegment(pose->q, static_cast<Limb>(l)) = *q;
          // Still in its old bar (the lift's first leg) or in the new one (the seat's last): the
          // hook may touch that bar.
          const bool in_old = k == 0 && last_.hooked[l] &&
                              (p - way.lift.front()).norm() < clearance - 1e-6;
          const bool in_new =
              k == 2 && g.hooked[l] && (p - way.seat.back()).norm() < clearance - 1e-6;
          std::array<bool, kNumLimbs> hooked = g.hooked;
          hooked[l] = in_old || in_new;
          ValidityReport r = m_.CheckPose(*pose, hooked, /*self=*/false);
          if (!r.ok) {
            std::ostringstream m;
            m.precision(3);
            m << std::fixed << "on its way (" << legs[k].name << ", at " << p.x() << " " << p.y()
              << " " << p.z() << ") " << kLimbNames[l] << ": " << r.message;
            r.message = m.str();
            return r;
          }
        }
      }
    }
    return {};
  }

  ValidityReport Valid(const LadderGrasp& g, const Isometry3d& torso) const {
    ValidityReport r = m_.Check(g, torso);
    if (!r.ok) {
      r.message = "the new targets: " + r.message;
      return r;
    }
    r = HookWayValid(g, torso);
    if (!r.ok) return r;
    // The limbs that have not moved yet, from the new torso (hooked as they were). The
    // controller moves the torso first only once two hooks hold it.
    int holding = 0;
    for (bool h : last_.hooked) holding += h ? 1 : 0;
    if (holding < 2) return r;
    r = m_.Check(last_, torso);
    if (!r.ok) r.message = "the previous targets: " + r.message;
    return r;
  }

  // The torso pose nearest `nominal` (grid along the ladder's normal and the vertical, not nearer
  // the ladder than `max_toward`) with the largest reach margin (each centimetre of margin given
  // up costs 2 cm of distance), whose poses are valid.
  std::optional<RootPose> SearchTorso(const RootPose& nominal, const LadderGrasp& g, double min_z,
                                      double max_toward, std::string* why) const {
    const LadderMountingOptions& o = m_.options_;
    struct Candidate {
      double score;
      RootPose pose;
    };
    std::vector<Candidate> candidates;
    const int max_cm = static_cast<int>(std::round(100 * o.torso_margin));
    const int n = static_cast<int>(std::round(o.torso_search / o.torso_grid));
    for (int i = -n; i <= n; ++i) {
      const double dx = i * o.torso_grid;
      if (dx > max_toward + 1e-9) continue;
      for (int j = -n; j <= n; ++j) {
        const double dz = j * o.torso_grid;
        RootPose r = nominal;
        r.x += dx * frame_.forward.x();
        r.y += dx * frame_.forward.y();
        r.z += dz;
        if (r.z < min_z) continue;
        const Isometry3d t = PoseOf(r);
        if (!ReachesAll(t, g, 0.0)) continue;
        int cm = 0;
        for (int c = max_cm; c > 0; --c) {
          if (ReachesAll(t, g, 0.01 * c)) {
            cm = c;
            break;
          }
        }
        candidates.push_back({std::hypot(dx, dz) + 0.02 * (max_cm - cm), r});
      }
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& a, const Candidate& b) { return a.score < b.score; });
    std::string first;
    int checked = 0;
    for (const Candidate& c : candidates) {
      const ValidityReport v = Valid(g, PoseOf(c.pose));
      if (v.ok) return c.pose;
      spdlog::trace("ladder tracking: torso ({:.3f} {:.3f} {:.3f}): {}", c.pose.x, c.pose.y,
                    c.pose.z, v.message);
      if (first.empty()) first = v.message;
      if (++checked >= 40) break;
    }
    std::ostringstream m;
    m << "no torso pose within " << o.torso_search << " m of (" << Vec(nominal.Position())
      << ") reaches every old and new target";
    if (!candidates.empty()) {
      m << " validly; the best reaching one: " << first;
    } else {
      m << "; from it not:";
      const Isometry3d t = PoseOf(nominal);
      for (const LadderGrasp* k : {&last_, &g}) {
        for (int l = 0; l < kNumLimbs; ++l) {
          if (!LimbReaches(l, t, Target(k->targets[l]))) {
            m << (k == &g ? " new " : " old ") << kLimbNames[l] << " ("
              << Vec(k->targets[l].position) << ")";
          }
        }
      }
    }
    *why = m.str();
    return std::nullopt;
  }

  LadderMounting& m_;
  LadderFrame frame_;
  LadderGrasp last_;
  std::vector<LadderGrasp> grasps_;
  std::vector<std::string> labels_;
  std::string failure_;
};

// --- LadderMounting ----------------------------------------------------------------------------

LadderMounting::LadderMounting(const RobotModel& robot, const WorldModel& world,
                               LadderMountingOptions options)
    : robot_(robot), world_(world), options_(options), body_(robot) {
  standing_ = std::make_unique<FullBodyValidity>(robot, world);
  ValidityOptions reaching;
  reaching.body_clearance = options.reach_clearance;
  reaching_ = std::make_unique<FullBodyValidity>(robot, world, reaching);
  ValidityOptions hanging;
  hanging.body_clearance = options.body_clearance;
  hanging.stability_margin = -std::numeric_limits<double>::infinity();
  hanging_ = std::make_unique<FullBodyValidity>(robot, world, hanging);
  hanging.check_self = false;
  hook_way_ = std::make_unique<FullBodyValidity>(robot, world, hanging);
}

LadderMounting::~LadderMounting() = default;

Isometry3d LadderMounting::TorsoPoseFor(const LadderGrasp& grasp) const {
  if (grasp.torso) return PoseOf(*grasp.torso);
  Vector3d mean = Vector3d::Zero();
  for (const auto& t : grasp.targets) mean += t.position / kNumLimbs;
  const Vector3d f = Forward(grasp);
  return PoseOf(Upright(mean - options_.torso_back * f + options_.torso_up * Vector3d::UnitZ(), f));
}

IkResult LadderMounting::SolveAsController(int l, const Isometry3d& local,
                                           const LimbJoints& seed) const {
  const Limb limb = static_cast<Limb>(l);
  IkResult ik;
  // As the controller: legs with the knee ahead where that is in reach.
  if (IsLeg(l)) {
    IkOptions knee_ahead;
    knee_ahead.swivel = 0.0;
    ik = SolveLimbPose(robot_, limb, local, seed, knee_ahead, EndFrame::kHook);
  }
  if (!ik.ok()) ik = SolveLimbPose(robot_, limb, local, seed, {}, EndFrame::kHook);
  return ik;
}

std::optional<BodyPose> LadderMounting::PoseFor(const LadderGrasp& grasp,
                                                const Isometry3d& torso) const {
  BodyPose pose;
  pose.root = torso;
  pose.q = body_.stand().q;
  for (int l = 0; l < kNumLimbs; ++l) {
    const Limb limb = static_cast<Limb>(l);
    const Isometry3d target =
        torso.inverse() * MakePose(grasp.targets[l].position, grasp.targets[l].orientation.normalized());
    const IkResult ik = SolveAsController(l, target, LimbSegment(body_.stand().q, limb));
    if (!ik.ok()) return std::nullopt;
    LimbSegment(pose.q, limb) = ik.q;
  }
  return pose;
}

std::optional<LimbJoints> LadderMounting::SolveHook(int l, const Isometry3d& torso,
                                                    const Isometry3d& target,
                                                    const LimbJoints& seed) const {
  const IkResult ik = SolveAsController(l, torso.inverse() * target, seed);
  if (ik.status == IkStatus::kSuccess || ik.status == IkStatus::kJointLimits) return ik.q;
  return std::nullopt;
}

bool LadderMounting::Reaches(const LadderGrasp& grasp, const Isometry3d& torso) const {
  return PoseFor(grasp, torso).has_value();
}

ValidityReport LadderMounting::Check(const LadderGrasp& grasp, const Isometry3d& torso) const {
  const auto pose = PoseFor(grasp, torso);
  if (!pose) return {false, "a limb does not reach its target from the torso pose"};
  return CheckPose(*pose, grasp.hooked);
}

ValidityReport LadderMounting::CheckPose(const BodyPose& pose,
                                         const std::array<bool, kNumLimbs>& hooked,
                                         bool self) const {
  LimbContacts contacts;
  bool any_hook = false;
  for (int l = 0; l < kNumLimbs; ++l) {
    contacts.hook[l] = hooked[l];
    // Feet touch the world on purpose: standing, on a rung, flat on the platform.
    contacts.sole[l] = IsLeg(l);
    any_hook = any_hook || hooked[l];
  }
  if (!self && any_hook) return hook_way_->Check(pose, contacts);
  return (any_hook ? hanging_ : standing_)->Check(pose, contacts);
}

std::optional<LadderMotion> LadderMounting::Mount(const Isometry3d& left, const Isometry3d& right,
                                                  const LadderGrasp& first, std::string* why) {
  auto fail = [&](const std::string& m) -> std::optional<LadderMotion> {
    if (why != nullptr) *why = "mount: " + m;
    return std::nullopt;
  };
  const Vector3d hands_mid =
      0.5 * (first.targets[kArms[0]].position + first.targets[kArms[1]].position);
  const Bar* hand_rung = NearestBar(world_.rungs, hands_mid, 0.35);
  if (hand_rung == nullptr) return fail("the first ladder grasp's hands are on no rung");
  const LadderFrame frame = FrameOf(*hand_rung, Forward(first));
  const Bar* foot_rung =
      NearestBar(world_.rungs,
                 0.5 * (first.targets[kLegs[0]].position + first.targets[kLegs[1]].position), 0.35);
  if (foot_rung == nullptr) return fail("the first ladder grasp's feet are on no rung");
  std::string problem;
  const auto start = StandPostureAt(body_, left, right, &problem);
  if (!start) return fail("no stand posture at the ladder's foot: " + problem);
  // The hand rung: phase 1's, else higher ones up to `hands_above_feet` over the feet's rung
  // (a low rung close in front of the body has the elbows against the torso).
  // `ladder` outlives the loop: `candidates` points into it.
  const std::vector<Bar> ladder = LadderOf(world_, *hand_rung);
  std::vector<const Bar*> candidates;
  for (const Bar& r : ladder) {
    if (r.Midpoint().z() >= hand_rung->Midpoint().z() - 1e-6 &&
        r.Midpoint().z() <= foot_rung->Midpoint().z() + options_.hands_above_feet + 1e-6) {
      candidates.push_back(&r);
    }
  }
  if (candidates.empty()) candidates.push_back(hand_rung);
  std::string first_problem;
  for (double lean : {0.0, 0.1, 0.2}) {
    for (double spread : {options_.hand_spread, 0.2, 0.27}) {
      for (const Bar* rung : candidates) {
        std::string problem;
        auto m = MountOnto(left, right, *start, frame, *rung, *foot_rung, spread, lean, &problem);
        if (m) return m;
        first_problem += (first_problem.empty() ? "" : "; ") + problem;
      }
    }
  }
  return fail(first_problem);
}

std::optional<LadderMotion> LadderMounting::MountOnto(const Isometry3d& left,
                                                      const Isometry3d& right,
                                                      const BodyPose& stand_pose,
                                                      const LadderFrame& frame,
                                                      const Bar& hand_rung, const Bar& foot_rung,
                                                      double spread, double lean,
                                                      std::string* why) {
  auto fail = [&](const std::string& m) -> std::optional<LadderMotion> {
    *why = m;
    return std::nullopt;
  };
  const std::optional<BodyPose> start = stand_pose;
  const Vector3d up = Vector3d::UnitZ();
  std::string problem;
  std::array<Vector3d, 2> hand_target;
  for (int a = 0; a < 2; ++a) {
    hand_target[a] = OnRung(hand_rung, frame.left, SideOf(kArms[a]) * spread);
  }
  const Eigen::Vector2d com = 0.5 * (left.translation() + right.translation()).head<2>() +
                              options_.mount_com_ahead * frame.forward.head<2>();
  LadderMotion motion;
  BodyPose pose = *start;
  KinematicsData fk(robot_);
  ForwardKinematics(robot_, start->root, start->q, &fk);
  std::array<Vector3d, 2> hooks0;
  std::array<Quaterniond, 2> hook0_orientation;
  for (int a = 0; a < 2; ++a) {
    hooks0[a] = fk.HookPose(static_cast<Limb>(kArms[a])).translation();
    hook0_orientation[a] = Quaterniond(fk.HookPose(static_cast<Limb>(kArms[a])).linear());
  }
  // Up first (in front of the body), then over to the pre-seat point: above and behind the
  // target, where the controller's seat begins.
  for (int k = 1; k <= options_.reach_steps; ++k) {
    const double s = static_cast<double>(k) / options_.reach_steps;
    auto solve = [&](const Isometry3d& r) -> std::optional<JointVector> {
      HookTargets hands;
      for (int a = 0; a < 2; ++a) {
        const HookWayParams& way = options_.hook_way;
        const Vector3d goal = hand_target[a] + way.clearance * up - way.standoff * frame.forward;
        // Forward and up first, inwards (across the body's front) last: moved inwards at
        // once, the forearm went through the torso.
        const Vector3d d = goal - hooks0[a];
        const Vector3d inward = d.dot(frame.left) * frame.left;
        const double s_in = std::clamp((s - 0.34) / 0.66, 0.0, 1.0);
        hands.push_back(
            {static_cast<Limb>(kArms[a]), Vector3d(hooks0[a] + s * (d - inward) + s_in * inward)});
      }
      // Legs onto their soles (whole-body IK), arms by the analytic limb IK to full hook poses:
      // the hook turning from its standing orientation to level, facing the ladder, tilted
      // about the bar by the smallest angle that reaches (position-only IK let the hand's
      // plate turn into the torso).
      std::optional<JointVector> q =
          body_.Solve(r, {{Limb::kLeftLeg, left}, {Limb::kRightLeg, right}}, {}, pose.q, &problem);
      if (!q) return std::nullopt;
      for (const auto& [limb, p] : hands) {
        bool found = false;
        for (double tilt : {0.0, 0.2, -0.2, 0.4, -0.4, 0.6, -0.6, 0.8, -0.8}) {
          const Quaterniond goal(Facing(frame.forward) *
                                 Eigen::AngleAxisd(tilt, Vector3d::UnitY()).toRotationMatrix());
          const Quaterniond o = hook0_orientation[LimbIndex(limb) - 2].slerp(s, goal);
          const IkResult ik = SolveLimbPose(robot_, limb, r.inverse() * MakePose(p, o),
                                            LimbSegment(*q, limb), {}, EndFrame::kHook);
          if (ik.ok()) {
            LimbSegment(*q, limb) = ik.q;
            found = true;
            break;
          }
        }
        if (!found) {
          problem = std::string(kLimbNames[LimbIndex(limb)]) + " does not reach its pre-seat way";
          return std::nullopt;
        }
      }
      return q;
    };
    // Leaning back by `lean` at the end of the reach: the shoulders stay back from the ladder's
    // plane (its stiles are barely wider than the shoulders).
    Isometry3d root = pose.root;
    root.linear() = start->root.linear() *
                    Eigen::AngleAxisd(-lean * s, Vector3d::UnitY()).toRotationMatrix();
    const auto next = body_.Balance(root, com, solve);
    if (!next) return fail("reach " + std::to_string(k) + " to " + hand_rung.name + " at " + std::to_string(spread) + " lean " + std::to_string(lean) + ": " + problem);
    ValidityReport v = reaching_->Check(*next, LimbContacts::Feet());
    if (v.ok) v = reaching_->CheckMotion(pose, *next, LimbContacts::Feet());
    if (!v.ok) return fail("reach " + std::to_string(k) + " to " + hand_rung.name + " at " + std::to_string(spread) + " lean " + std::to_string(lean) + ": " + v.message);
    motion.reach.Add(*next, LimbContacts::Feet(), options_.reach_time);
    pose = *next;
  }
  // The grasp the robot holds after the reach: hooks where FK puts them, none latched.
  LadderGrasp now;
  ForwardKinematics(robot_, pose.root, pose.q, &fk);
  for (int l = 0; l < kNumLimbs; ++l) {
    const Isometry3d h = fk.HookPose(static_cast<Limb>(l));
    now.targets[l].position = h.translation();
    now.targets[l].orientation = Quaterniond(h.linear());
  }
  Builder b(*this, now, frame);
  for (int a = 0; a < 2; ++a) {
    b.pos[kArms[a]] = hand_target[a];
    b.hooked[kArms[a]] = true;
  }
  // The torso goes where the climb's first grasp will keep it (behind the rungs that grasp
  // holds), the feet still standing: the body hangs back from the hands.
  const Vector3d mean = 0.5 * (foot_rung.Midpoint() + hand_rung.Midpoint());
  TorsoSearch search;
  search.nominal = Upright(mean - options_.torso_back * frame.forward + options_.torso_up * up,
                           frame.forward);
  if (!b.Add("hands onto the hand rung", search)) return fail(b.failure());
  motion.grasps = b.grasps();
  motion.labels = b.labels();
  return motion;
}

std::optional<LadderMotion> LadderMounting::Climb(const LadderGrasp& from,
                                                  const std::vector<LadderGrasp>& phase1,
                                                  std::string* why) {
  if (phase1.empty()) return LadderMotion{};
  const Bar* rung0 = NearestBar(world_.rungs, phase1.front().targets[kLegs[0]].position, 0.35);
  if (rung0 == nullptr) {
    if (why != nullptr) *why = "climb: the first grasp's left foot is on no rung";
    return std::nullopt;
  }
  const LadderFrame frame = FrameOf(*rung0, Forward(phase1.front()));
  Builder b(*this, from, frame);
  for (std::size_t i = 0; i < phase1.size(); ++i) {
    const LadderGrasp& p = phase1[i];
    bool hands_on_stiles = true;
    for (int a : kArms) {
      const Bar* stile = NearestBar(world_.handrails, p.targets[a].position, 0.05);
      hands_on_stiles = hands_on_stiles && stile != nullptr && Upright(*stile);
    }
    const std::array<Vector3d, kNumLimbs> before = b.pos;
    for (int l = 0; l < kNumLimbs; ++l) {
      b.hooked[l] = p.hooked[l];
      const Vector3d& t = p.targets[l].position;
      const Bar* rung = NearestBar(world_.rungs, t, 0.05);
      if (rung != nullptr) {
        const double spread = IsLeg(l) ? (hands_on_stiles ? options_.stile_foot_spread
                                                          : options_.foot_spread)
                                       : options_.hand_spread;
        b.pos[l] = OnRung(*rung, frame.left, SideOf(l) * spread);
        b.base[l] = Facing(frame.forward);
        continue;
      }
      const Bar* rail = NearestBar(world_.handrails, t, 0.05);
      b.pos[l] = rail != nullptr ? rail->ClosestPointOnAxis(t) : t;
      // On an upright bar the hook lies on its side, its top bar inboard: it comes from inside
      // and closes outwards.
      b.base[l] = Facing(frame.forward);
      if (rail != nullptr && Upright(*rail)) {
        b.base[l] = Facing(frame.forward) *
                    Eigen::AngleAxisd(SideOf(l) * M_PI / 2, Vector3d::UnitX()).toRotationMatrix();
      }
    }
    auto search = [&]() {
      TorsoSearch search;
      if (hands_on_stiles) {
        const double feet_z = 0.5 * (b.pos[0].z() + b.pos[1].z());
        const double hands_z = 0.5 * (b.pos[2].z() + b.pos[3].z());
        const Vector3d mid = 0.5 * (b.pos[0] + b.pos[1]);
        Vector3d t = mid - options_.stile_torso_back * frame.forward;
        t.z() = 0.5 * (feet_z + hands_z) + options_.torso_up;
        search.nominal = Upright(t, frame.forward);
      }
      return search;
    };
    // Hands and feet in grasps of their own (in the climb's direction: hands first going up),
    // each with its torso: from one torso the old feet and the new hands were 1.2 m apart, more
    // than the limbs reach with a margin.
    bool hands_move = false, feet_move = false;
    for (int l = 0; l < kNumLimbs; ++l) {
      const bool moves = (b.pos[l] - before[l]).norm() > 1e-6;
      (IsLeg(l) ? feet_move : hands_move) |= moves;
    }
    if (hands_move && feet_move) {
      const bool up = (b.pos[2] + b.pos[3] - before[2] - before[3]).z() >= 0.0;
      const std::array<Vector3d, kNumLimbs> all = b.pos;
      const std::array<bool, kNumLimbs> hooks = b.hooked;
      for (int l = 0; l < kNumLimbs; ++l) {
        if (IsLeg(l) == up) {
          b.pos[l] = before[l];
          b.hooked[l] = b.last().hooked[l];
        }
      }
      if (!b.Add("climb " + std::to_string(i) + (up ? " hands" : " feet"), search())) {
        if (why != nullptr) *why = "climb: " + b.failure();
        return std::nullopt;
      }
      b.pos = all;
      b.hooked = hooks;
    }
    if (!b.Add("climb " + std::to_string(i), search())) {
      if (why != nullptr) *why = "climb: " + b.failure();
      return std::nullopt;
    }
  }
  LadderMotion m;
  m.grasps = b.grasps();
  m.labels = b.labels();
  return m;
}

std::optional<LadderMotion> LadderMounting::Dismount(const LadderGrasp& from, const Isometry3d& left,
                                                     const Isometry3d& right, std::string* why) {
  auto fail = [&](const std::string& m) -> std::optional<LadderMotion> {
    if (why != nullptr) *why = "dismount: " + m;
    return std::nullopt;
  };
  const Vector3d feet_mid =
      0.5 * (from.targets[kLegs[0]].position + from.targets[kLegs[1]].position);
  const Bar* feet_rung = NearestBar(world_.rungs, feet_mid, 0.35);
  if (feet_rung == nullptr) return fail("the last ladder grasp's feet are on no rung");
  const LadderFrame frame = FrameOf(*feet_rung, Forward(from));
  const Vector3d f = frame.forward, lft = frame.left, up = Vector3d::UnitZ();
  const std::vector<Bar> rungs = LadderOf(world_, *feet_rung);
  const double platform_z = 0.5 * (left.translation().z() + right.translation().z());
  // The top rung: the highest one level with the platform (or just below it).
  int top = -1, at = -1;
  for (int i = 0; i < static_cast<int>(rungs.size()); ++i) {
    if (rungs[i].Midpoint().z() <= platform_z + 0.05) top = i;
    if ((rungs[i].Midpoint() - feet_rung->Midpoint()).norm() < 1e-6) at = i;
  }
  if (top < 0 || at < 0) return fail("no rung of the ladder at or below the platform's height");
  if (platform_z - rungs[top].Midpoint().z() > 0.35) {
    return fail("the ladder's top rung is more than 0.35 m below the platform");
  }
  // The stiles: upright handrails beside the rungs' ends.
  std::array<const Bar*, 2> stile{nullptr, nullptr};
  for (int a = 0; a < 2; ++a) {
    const double s = SideOf(kArms[a]);
    const Vector3d end = rungs[top].Midpoint() + s * 0.5 * rungs[top].Length() * lft;
    double best = 0.1;
    for (const Bar& b : world_.handrails) {
      if (!Upright(b)) continue;
      const Vector3d p = b.ClosestPointOnAxis(end);
      const double d = (p - end).head<2>().norm();
      if (d < best && std::max(b.a.z(), b.b.z()) > platform_z + 0.3) {
        best = d;
        stile[a] = &b;
      }
    }
  }
  Builder b(*this, from, frame);
  auto stile_torso = [&]() {
    const double feet_z = 0.5 * (b.pos[0].z() + b.pos[1].z());
    const double hands_z = 0.5 * (b.pos[2].z() + b.pos[3].z());
    Vector3d t = 0.5 * (b.pos[0] + b.pos[1]) - options_.stile_torso_back * f;
    t.z() = 0.5 * (feet_z + hands_z) + options_.torso_up;
    TorsoSearch s;
    s.nominal = Upright(t, f);
    return s;
  };
  // 1. Up to the top rung: hands up the stiles (at most `hands_above_feet` over the next rung),
  // feet wide to the next rung.
  for (int i = at + 1; i <= top; ++i) {
    if (stile[0] == nullptr || stile[1] == nullptr) {
      return fail("climbing on to the top rung needs a stile on each side of the rungs");
    }
    const double next_z = rungs[i].Midpoint().z();
    for (int a = 0; a < 2; ++a) {
      const Bar& st = *stile[a];
      const double z = std::min(next_z + options_.hands_above_feet,
                                std::max(st.a.z(), st.b.z()) - options_.stile_top_margin);
      Vector3d p = st.ClosestPointOnAxis(rungs[i].Midpoint());
      const Vector3d d = Direction(st);
      p += (z - p.z()) / d.z() * d;
      b.pos[kArms[a]] = p;
      b.hooked[kArms[a]] = true;
      b.base[kArms[a]] =
          Facing(f) * Eigen::AngleAxisd(SideOf(kArms[a]) * M_PI / 2, Vector3d::UnitX())
                          .toRotationMatrix();
    }
    if (!b.Add("hands up the stiles", stile_torso())) return fail(b.failure());
    for (int leg : kLegs) {
      b.pos[leg] = OnRung(rungs[i], lft, SideOf(leg) * options_.stile_foot_spread);
      b.hooked[leg] = true;
      b.base[leg] = Facing(f);
    }
    if (!b.Add("feet onto the next rung", stile_torso())) return fail(b.failure());
  }
  const Vector3d top_mid = rungs[top].Midpoint();
  const double feet_z = top_mid.z();
  // 2. Holds over the platform: points on horizontal handrails, per side, best first.
  struct Hold {
    double score;
    Vector3d p;
    Matrix3d base;
  };
  std::array<std::vector<Hold>, 2> holds;
  for (const Bar& bar : world_.handrails) {
    const Vector3d d = Direction(bar);
    if (std::abs(d.z()) > 0.3) continue;
    const double len = bar.Length();
    for (double s = options_.hold_end_margin; s <= len - options_.hold_end_margin + 1e-9;
         s += 0.02) {
      const Vector3d p = bar.a + s * d;
      const Vector3d r = p - top_mid;
      const double height = p.z() - platform_z, behind = r.dot(f), side = r.dot(lft);
      if (height < options_.hold_min_height || height > options_.hold_max_height) continue;
      if (behind < options_.hold_min_behind || behind > options_.hold_max_behind) continue;
      // Over the platform's face.
      const auto face = world_.SupportHeightAt(p.x(), p.y(), 0.0, platform_z + 0.05);
      if (!face || std::abs(*face - platform_z) > 0.05) continue;
      // The hook faces across the bar, forward or outward (the hand comes from inside).
      for (int a = 0; a < 2; ++a) {
        const double sgn = SideOf(kArms[a]);
        if (sgn * side < 0.0 || std::abs(side) > options_.hold_max_side) continue;
        Vector3d facing = Horizontal(up.cross(d));
        if (facing.dot(f + sgn * lft) < 0) facing = -facing;
        // Preferred: 0.3 m behind the rung line, a shoulder's width apart.
        const double score = std::abs(behind - 0.3) + std::abs(std::abs(side) - 0.25);
        if (behind > options_.first_hold_max_behind) {
          holds[a].push_back({1e3 + score, p, Facing(facing)});  // later holds only
          continue;
        }
        holds[a].push_back({score, p, Facing(facing)});
      }
    }
  }
  for (auto& h : holds) {
    std::sort(h.begin(), h.end(), [](const Hold& x, const Hold& y) { return x.score < y.score; });
  }
  if (holds[0].empty() || holds[1].empty()) {
    return fail("no handrail over the platform to hold on either side (horizontal bars " +
                std::to_string(options_.hold_min_height) + "-" +
                std::to_string(options_.hold_max_height) + " m above it, " +
                std::to_string(options_.hold_min_behind) + "-" +
                std::to_string(options_.hold_max_behind) + " m behind the top rung)");
  }
  // Hold pairs: mirror-like ones first (the same rank on both sides), then others.
  std::vector<std::pair<int, int>> pairs;
  const int n = static_cast<int>(std::min(holds[0].size(), holds[1].size()));
  for (int k = 0; k < n && static_cast<int>(pairs.size()) < options_.max_hold_choices; k += 3) {
    if (holds[0][k].score >= 1e3 || holds[1][k].score >= 1e3) break;
    pairs.push_back({k, k});
  }
  // Torso poses, from the top rung's middle.
  const auto at_rung = [&](double behind, double above) {
    Vector3d p = top_mid + behind * f;
    p.z() = feet_z + above;
    return Upright(p, f);
  };
  std::string problem;
  const auto stand = StandPostureAt(body_, left, right, &problem);
  if (!stand) return fail("no stand posture at the platform stance: " + problem);
  KinematicsData fk(robot_);
  ForwardKinematics(robot_, body_.stand().root, body_.stand().q, &fk);
  std::array<Isometry3d, 2> sole_to_hook;
  for (int leg : kLegs) {
    sole_to_hook[leg] =
        fk.SolePose(static_cast<Limb>(leg)).inverse() * fk.HookPose(static_cast<Limb>(leg));
  }
  const std::array<Isometry3d, 2> soles = {left, right};
  std::string first_problem;
  for (const auto& [i, j] : pairs) {
    Builder c = b;
    auto attempt = [&]() -> bool {
      const std::array<const Hold*, 2> hold = {&holds[0][i], &holds[1][j]};
      for (int a = 0; a < 2; ++a) {
        c.pos[kArms[a]] = hold[a]->p;
        c.hooked[kArms[a]] = true;
        c.base[kArms[a]] = hold[a]->base;
      }
      TorsoSearch s;
      s.nominal = at_rung(options_.top_torso_behind, options_.top_torso_up);
      if (!c.Add("hands onto the holds over the platform", s)) return false;
      s.nominal = at_rung(options_.top_torso_behind, options_.rise_torso_up);
      if (!c.Add("torso up", s)) return false;
      s.nominal = at_rung(0.0, options_.rise_torso_up);
      if (!c.Add("torso forward over the top rung", s)) return false;
      // The feet one by one flat onto the platform, at the stance the biped segment starts
      // from; the torso may come nearer the ladder now (the knee of the foot on the platform is
      // over the top rung).
      s.max_toward = 0.1;
      for (int leg : kLegs) {
        const Isometry3d hook = soles[leg] * sole_to_hook[leg];
        c.pos[leg] = hook.translation();
        c.hooked[leg] = false;
        c.fixed[leg] = Quaterniond(hook.linear());
        if (!c.Add(std::string(leg == 0 ? "left" : "right") + " foot onto the platform", s)) {
          return false;
        }
      }
      // The hands forward along their holds, one at a time, in front of where the torso will
      // stand (holds beside the torso had the elbows against it).
      const double stand_behind = (stand->root.translation() - top_mid).dot(f);
      for (int a = 0; a < 2; ++a) {
        const Hold* best = nullptr;
        for (const Hold& h : holds[a]) {
          const double behind = (h.p - top_mid).dot(f);
          const double d = std::abs(behind - (stand_behind + options_.stand_hold_ahead));
          if (best == nullptr ||
              d < std::abs((best->p - top_mid).dot(f) - (stand_behind + options_.stand_hold_ahead))) {
            best = &h;
          }
        }
        if ((best->p - c.pos[kArms[a]]).norm() < 0.05) continue;
        c.pos[kArms[a]] = best->p;
        c.base[kArms[a]] = best->base;
        s.nominal = at_rung(0.5 * options_.over_torso_behind, options_.rise_torso_up);
        if (!c.Add(std::string(a == 0 ? "left" : "right") + " hand forward on its hold", s)) {
          return false;
        }
      }
      s.nominal = at_rung(options_.over_torso_behind, options_.over_torso_up);
      if (!c.Add("torso over the platform", s)) return false;
      RootPose stand_torso = ToRootPose(stand->root);
      s.nominal = stand_torso;
      if (!c.Add("standing on the platform", s)) return false;
      // Let go: the hands into the carrying posture from the torso the last grasp keeps.
      const Isometry3d torso = PoseOf(*c.last().torso);
      for (int a = 0; a < 2; ++a) {
        const Vector3d local(options_.carry_forward, SideOf(kArms[a]) * options_.carry_side,
                             options_.carry_up);
        c.pos[kArms[a]] = torso * local;
        c.hooked[kArms[a]] = false;
        c.fixed[kArms[a]] = Quaterniond(torso.linear());
      }
      s.nominal = *c.last().torso;
      s.max_toward = 0.0;
      return c.Add("hands free", s);
    };
    if (attempt()) {
      LadderMotion m;
      m.grasps = c.grasps();
      m.labels = c.labels();
      return m;
    }
    spdlog::debug("dismount: hold pair ({:.3f} {:.3f} {:.3f}) ({:.3f} {:.3f} {:.3f}): {}",
                  holds[0][i].p.x(), holds[0][i].p.y(), holds[0][i].p.z(), holds[1][j].p.x(),
                  holds[1][j].p.y(), holds[1][j].p.z(), c.failure());
    if (first_problem.empty()) first_problem = c.failure();
  }
  return fail("no hold pair over the platform works (" + std::to_string(pairs.size()) +
              " tried); the best: " + first_problem);
}

}  // namespace hmp::planner
