#include "planner/adaptive/tracking.h"

#include <chrono>
#include <cmath>
#include <functional>
#include <optional>
#include <sstream>

#include <spdlog/spdlog.h>

#include "planner/fullbody/fullbody_search.h"
#include "planner/fullbody/fullbody_validity.h"
#include "planner/fullbody/kneeling.h"
#include "planner/fullbody/ladder_mounting.h"
#include "planner/fullbody/quasi_static_stepping.h"
#include "planner/fullbody/whole_body_motion.h"

namespace hmp::planner {

using Eigen::Isometry3d;
using Eigen::Vector3d;

const char* ToString(TrackingStatus status) {
  switch (status) {
    case TrackingStatus::kSuccess:
      return "success";
    case TrackingStatus::kFailed:
      return "failed";
    case TrackingStatus::kTimeLimit:
      return "time_limit";
    case TrackingStatus::kLadderNotTracked:
      return "ladder_not_tracked";
  }
  return "?";
}

namespace {


// The kneel and stand-up parameters to try, nominal first, then ever further from it.
std::vector<KneelParameters> KneelCandidates() {
  std::vector<KneelParameters> out;
  for (double pitch : {1.05, 0.95, 1.15}) {
    for (double height : {0.55, 0.50, 0.60}) {
      KneelParameters p;
      p.touch_down_pitch = pitch;
      p.touch_down_height = height;
      out.push_back(p);
    }
  }
  return out;
}

std::vector<SteppingParameters> SteppingCandidates() {
  std::vector<SteppingParameters> out;
  for (double arm_out : {0.0, 0.2}) {
    for (double arm_back : {0.0, 0.3}) {
      for (double clearance : {0.06, 0.09, 0.12}) {
        for (double lean : {0.25, 0.15, 0.35}) {
          SteppingParameters p;
          p.clearance = clearance;
          p.lean = lean;
          p.arm_out = arm_out;
          p.arm_back = arm_back;
          out.push_back(p);
        }
      }
    }
  }
  // Then the hands carried in front of the chest. Hands close together keep the elbows in
  // (0.25 m out at 0.12 m, inside the shoulders at 0.27 m; further apart they stick out further,
  // and further forward the robot tipped over in physics).
  for (double side : {0.12, 0.08}) {
    for (double clearance : {0.06, 0.09, 0.12}) {
      for (double lean : {0.25, 0.15, 0.35}) {
        SteppingParameters p;
        p.clearance = clearance;
        p.lean = lean;
        p.carry_arms = true;
        p.carry_side = side;
        out.push_back(p);
      }
    }
  }
  return out;
}

class Tracker {
 public:
  Tracker(const WorldModel& world, const RobotModel& robot, const TrackingOptions& options)
      : world_(world), body_(robot), validity_(robot, world), ladder_(robot, world),
        fullbody_(robot, world), options_(options),
        start_(std::chrono::steady_clock::now()) {}

  // Resumable at phase-1 segment boundaries: Begin() once, then TrackNext() until done().
  void Begin(const HybridPath& in) {
    in_ = &in;
    next_ = 0;
    done_ = in.segments.empty();
    result_ = TrackingResult{};
    result_.path.metadata = in.metadata;
    stance_.reset();
    previous_ = Representation::kBiped;
    if (done_) Succeed();
  }
  bool done() const { return done_; }
  int next_segment() const { return static_cast<int>(next_); }
  const TrackingResult& result() const { return result_; }

  // Tracks phase-1 segment next_segment(), appending its executable motion to result().path.
  // On failure result() says why and done() becomes true.
  void TrackNext() {
    if (done_) return;
    const std::size_t i = next_++;
    if (!TrackSegment(i)) {
      if (result_.status != TrackingStatus::kTimeLimit)
        result_.failed_segment = static_cast<int>(i);
      done_ = true;
      return;
    }
    previous_ = in_->segments[i].representation();
    if (next_ == in_->segments.size()) Succeed();
  }

  TrackingResult Run(const HybridPath& in) {
    Begin(in);
    while (!done_) TrackNext();
    return result_;
  }

 private:
  void Succeed() {
    done_ = true;
    result_.status = TrackingStatus::kSuccess;
    result_.time = Elapsed();
  }

  // One phase-1 segment; false (result_ failed) when it cannot be tracked.
  bool TrackSegment(std::size_t i) {
    TrackingResult& result = result_;
    std::optional<FootstepWaypoint>& stance = stance_;
    const Representation previous = previous_;
    const HybridPath& in = *in_;
    const Segment& s = in.segments[i];
    const std::string where = "segments[" + std::to_string(i) + "] (" +
                              ToString(s.representation()) + ")";
    if (OutOfTime()) return Failed(&result, TrackingStatus::kTimeLimit, where + ": out of time");
    switch (s.representation()) {
      case Representation::kBiped: {
        const auto& steps = s.As<FootstepWaypoint>();
        if (i > 0 && previous == Representation::kCrawl) {
          if (!s.executable) {
            return Failed(&result, TrackingStatus::kFailed,
                        where + ": standing up straight onto stairs is not supported");
          }
          std::optional<BodyMotion> up = Generate<KneelParameters>(
              KneelCandidates(), std::nullopt, LimbContacts::AllFours(),
              [&](const KneelParameters& p, std::string* why) {
                return StandUp(body_, SolePose(steps.front().left), SolePose(steps.front().right),
                               p, why);
              },
              where + ": standing up", &result);
          if (!up) return false;
          Emit(*up, &result);
        } else if (i > 0 && previous == Representation::kLadder && !options_.pass_ladders) {
          if (!Dismount(steps.front(), where, &result)) return false;
        }
        if (s.executable) {
          std::vector<FootstepWaypoint> walk;
          if (!WalkableSteps(steps, where, &walk, &result)) return false;
          result.path.AppendWaypoints(walk, true);
        } else {
          if (!stance) {
            return Failed(&result, TrackingStatus::kFailed,
                        where + ": footsteps that need full-body motion must follow a stance");
          }
          std::optional<BodyMotion> flight = Stairs(*stance, steps, where, &result);
          if (!flight) return false;
          Emit(*flight, &result);
        }
        stance = steps.back();
        break;
      }
      case Representation::kCrawl: {
        if (i > 0 && previous == Representation::kBiped) {
          if (!stance) return Failed(&result, TrackingStatus::kFailed, where + ": no stance to kneel from");
          std::string why;
          std::optional<BodyPose> standing =
              StandPostureAt(body_, SolePose(stance->left), SolePose(stance->right), &why);
          if (!standing) {
            return Failed(&result, TrackingStatus::kFailed,
                        where + ": no stand posture at the stance: " + why);
          }
          std::optional<BodyMotion> down = Generate<KneelParameters>(
              KneelCandidates(), *standing, LimbContacts::Feet(),
              [&](const KneelParameters& p, std::string* why) {
                return KneelDown(body_, SolePose(stance->left), SolePose(stance->right), p, why);
              },
              where + ": kneeling down", &result);
          if (!down) return false;
          if (!CheckCrawlStart(*down, s.As<CrawlPose>().front(), where, &result)) return false;
          Emit(*down, &result);
        } else if (i > 0 && previous == Representation::kLadder && !options_.pass_ladders) {
          return Failed(&result, TrackingStatus::kLadderNotTracked,
                      where + ": the ladder dismount has no full-body motion yet");
        }
        result.path.AppendSegment(s);
        stance.reset();
        break;
      }
      case Representation::kLadder:
        if (options_.pass_ladders) {
          result.path.AppendSegment(s);
        } else if (!Ladder(s.As<LadderGrasp>(), i > 0 ? std::optional(previous) : std::nullopt,
                           stance, where, &result)) {
          return false;
        }
        stance.reset();
        break;
      case Representation::kFullBody:
        result.path.AppendSegment(s);
        stance.reset();
        break;
    }
    return true;
  }

  bool Failed(TrackingResult* r, TrackingStatus status, const std::string& message) {
    Fail(r, status, message);
    return false;
  }

  double Elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  bool OutOfTime() const { return Elapsed() > options_.time_limit; }

  TrackingResult& Fail(TrackingResult* r, TrackingStatus status, const std::string& message) {
    r->status = status;
    r->message = message;
    r->time = Elapsed();
    return *r;
  }

  void Emit(const BodyMotion& m, TrackingResult* r) {
    r->path.AppendWaypoints(m.waypoints, true);
    r->fullbody_waypoints += static_cast<int>(m.waypoints.size());
    ++r->motions;
  }

  // Every pose of `m` and every move into it, from `start`.
  ValidityReport Validate(const BodyPose& start, const LimbContacts& start_contacts,
                          const BodyMotion& m) const {
    BodyPose before = start;
    LimbContacts before_contacts = start_contacts;
    for (std::size_t k = 0; k < m.poses.size(); ++k) {
      ValidityReport r = validity_.Check(m.poses[k], m.contacts[k]);
      if (r.ok) r = validity_.CheckMotion(before, m.poses[k], LimbContacts::Shared(before_contacts, m.contacts[k]));
      if (!r.ok) {
        r.message = "waypoint " + std::to_string(k) + ": " + r.message;
        return r;
      }
      before = m.poses[k];
      before_contacts = m.contacts[k];
    }
    return {};
  }

  // The search over a motion's parameters: the first candidate (cheapest first) whose motion
  // exists and is valid from `start`. nullopt (and `result` failed, naming the nominal motion's
  // problem) when none is.
  template <typename Params>
  std::optional<BodyMotion> Generate(
      const std::vector<Params>& candidates, const std::optional<BodyPose>& start,
      const LimbContacts& contacts,
      const std::function<std::optional<BodyMotion>(const Params&, std::string*)>& make,
      const std::string& what, TrackingResult* result) {
    std::string first_problem;
    for (const Params& p : candidates) {
      if (OutOfTime()) {
        Fail(result, TrackingStatus::kTimeLimit, what + ": out of time");
        return std::nullopt;
      }
      ++result->candidates_tried;
      std::string why;
      std::optional<BodyMotion> m = make(p, &why);
      if (m) {
        // No start given (standing up: the crawl leaves the robot in the motion's first pose).
        const BodyPose& from = start ? *start : m->poses.front();
        const ValidityReport v = Validate(from, contacts, *m);
        if (v.ok) return m;
        why = v.message;
      }
      spdlog::debug("{}: candidate {}: {}", what, result->candidates_tried, why);
      if (first_problem.empty()) first_problem = why;
    }
    Fail(result, TrackingStatus::kFailed,
         what + ": no valid motion among " + std::to_string(candidates.size()) +
             " parameter sets; the nominal one: " + first_problem);
    return std::nullopt;
  }

  std::optional<BodyMotion> Stairs(const FootstepWaypoint& from,
                                   const std::vector<FootstepWaypoint>& steps,
                                   const std::string& where, TrackingResult* result) {
    std::string why;
    // After a dismount the robot stands as the dismount left it (the hands in their carrying
    // posture, clear of the rails it walks out between), not in the stand posture.
    std::optional<BodyPose> standing = std::move(dismounted_);
    dismounted_.reset();
    if (!standing) standing = StandPostureAt(body_, SolePose(from.left), SolePose(from.right), &why);
    if (!standing) {
      Fail(result, TrackingStatus::kFailed,
           where + ": no stand posture at the stance before the steps: " + why);
      return std::nullopt;
    }
    auto make = [&](const SteppingParameters& p, std::string* why) -> std::optional<BodyMotion> {
      QuasiStaticStepper stepper(body_, *standing, SolePose(from.left), SolePose(from.right), p);
      for (const FootstepWaypoint& w : steps) {
        // The foot that is not the pivot is the one that moved to reach w.
        const int leg = w.pivot == Foot::kLeft ? 1 : 0;
        const FootPose& target = leg == 0 ? w.left : w.right;
        if (!stepper.Step(leg, SolePose(target))) {
          *why = stepper.failure();
          return std::nullopt;
        }
      }
      if (!stepper.Settle()) {
        *why = stepper.failure();
        return std::nullopt;
      }
      return stepper.motion();
    };
    const TrackingStatus status_before = result->status;
    const std::string message_before = result->message;
    std::optional<BodyMotion> generated;
    std::string generator_failure = where + ": full-body steps: the stepping generator is off";
    if (options_.stepping_generator) {
      generated = Generate<SteppingParameters>(SteppingCandidates(), *standing,
                                               LimbContacts::Feet(), make,
                                               where + ": full-body steps", result);
      if (generated || OutOfTime() || !options_.fullbody_search) return generated;
      generator_failure = result->message;
    }
    // No parameter set gives a valid motion: the full-body search, step by step.
    std::optional<BodyMotion> searched = SearchSteps(*standing, from, steps, &why, result);
    if (searched) {
      const ValidityReport v = Validate(*standing, LimbContacts::Feet(), *searched);
      if (v.ok) {
        spdlog::debug("{}: full-body steps by search ({})", where, generator_failure);
        result->status = status_before;
        result->message = message_before;
        return searched;
      }
      why = v.message;
    }
    Fail(result, TrackingStatus::kFailed,
         generator_failure + "; the full-body search: " + why);
    return std::nullopt;
  }

  // The high-dimensional search of tracking (planner/fullbody/fullbody_search.h) for footsteps
  // that no stepping parameter set makes valid: per step, from where the last one ended to the
  // moving foot loaded on its phase-1 foothold, in the tunnel around the steps' feet midpoints;
  // then straight into the stand posture at the last stance.
  std::optional<BodyMotion> SearchSteps(const BodyPose& standing, const FootstepWaypoint& from,
                                        const std::vector<FootstepWaypoint>& steps,
                                        std::string* why, TrackingResult* result) {
    auto mid = [](const FootstepWaypoint& w) {
      return Eigen::Vector2d(0.5 * (w.left.x + w.right.x), 0.5 * (w.left.y + w.right.y));
    };
    std::vector<Eigen::Vector2d> mids = {mid(from)};
    for (const FootstepWaypoint& w : steps) mids.push_back(mid(w));
    fullbody_.SetTunnel(Tunnel(mids, options_.tunnel_radius));
    FullBodyState state{standing, LimbContacts::Feet()};
    BodyMotion motion;
    for (std::size_t k = 0; k < steps.size(); ++k) {
      const FootstepWaypoint& w = steps[k];
      const bool left = w.pivot != Foot::kLeft;
      fullbody_.SetTargets({{left ? Limb::kLeftLeg : Limb::kRightLeg,
                             SolePose(left ? w.left : w.right)}});
      FullBodySearchOptions o;
      o.budget.max_seconds =
          std::min(options_.fullbody_step_time, std::max(0.0, options_.time_limit - Elapsed()));
      o.experience = options_.experience.get();
      o.experience_options = options_.experience_options;
      const FullBodySearchResult r = SearchFullBody(fullbody_, state, o);
      result->fullbody_expansions += r.stats.expansions;
      ++result->fullbody_searches;
      spdlog::debug("full-body search, step {}: {} after {} expansions", k, ToString(r.status),
                    r.stats.expansions);
      if (o.experience != nullptr) {
        spdlog::debug("full-body search, step {}: E-graph nodes placed {}, invalid here {}, on "
                      "other footholds {}; {} edges used, {} of {} snaps taken",
                      k, r.experience.nodes, r.experience.rejected, r.experience.off_footholds,
                      r.experience.edges_used, r.experience.snaps_taken, r.experience.snaps_tried);
      }
      result->experience_edges += r.experience.edges_used;
      result->snaps_tried += r.experience.snaps_tried;
      result->snaps_taken += r.experience.snaps_taken;
      if (!r.ok()) {
        *why = "step " + std::to_string(k) + ": " + r.message;
        if (spdlog::should_log(spdlog::level::debug)) {  // where it got stuck, and why
          for (const FullBodyMove& m : r.moves) {
            spdlog::debug("full-body search, step {}: best path: {}", k, m.label);
          }
          std::vector<std::string> refused;
          fullbody_.Moves(r.states.empty() ? state : r.states.back(), &refused);
          for (const std::string& w : refused) {
            spdlog::debug("full-body search, step {}: from the best state, refused: {}", k, w);
          }
        }
        return std::nullopt;
      }
      const BodyMotion piece = r.Motion();
      for (std::size_t j = 1; j < piece.poses.size(); ++j) {
        motion.Add(piece.poses[j], piece.contacts[j], *piece.waypoints[j].duration);
      }
      state = r.states.back();
    }
    const FootstepWaypoint& last = steps.back();
    std::optional<BodyPose> stand = StandPostureAt(body_, SolePose(last.left), SolePose(last.right), why);
    if (!stand) return std::nullopt;
    motion.Add(*stand, LimbContacts::Feet(), 2.0);
    return motion;
  }

  // The crawl segment starts where the kneel ended: its first COM within reach of the crawl
  // controller's first creep cycle (the segment contract, checked here rather than in physics).
  bool CheckCrawlStart(const BodyMotion& down, const CrawlPose& first, const std::string& where,
                       TrackingResult* result) {
    const Vector3d com = body_.Com(down.poses.back().root, down.poses.back().q);
    const double gap = (com.head<2>() - Eigen::Vector2d(first.x, first.y)).norm();
    if (gap > 0.05) {
      std::ostringstream m;
      m << where << ": the kneel ends with the COM " << gap
        << " m from the crawl segment's first pose (more than 0.05 m)";
      Fail(result, TrackingStatus::kFailed, m.str());
      return false;
    }
    return true;
  }

  // Phase 1's snap onto a stance (the feet side by side at a ladder's foot, facing it:
  // Transitions::LadderStance) moves both feet at once, up to 0.6 m and any turn; the walking
  // controller moves one foot per waypoint. Each such waypoint becomes a shuffle: the stance
  // (feet midpoint and heading) in equal parts of at most `kShuffleTurn` and `kShuffleShift`,
  // each part one step of each foot (the one that opens the stance first), every step within
  // the walking controller's reach from its pivot foot, every stance on a face and valid as a
  // full-body standing posture. Other waypoints are kept.
  bool WalkableSteps(const std::vector<FootstepWaypoint>& steps, const std::string& where,
                     std::vector<FootstepWaypoint>* out, TrackingResult* result) {
    out->clear();
    for (std::size_t k = 0; k < steps.size(); ++k) {
      if (k == 0 || !IsSnap(steps[k - 1], steps[k])) {
        out->push_back(steps[k]);
        continue;
      }
      std::string why;
      if (!Shuffle(steps[k - 1], steps[k], out, &why)) {
        Fail(result, TrackingStatus::kFailed,
             where + ": waypoint " + std::to_string(k) + " moves both feet; no shuffle onto it: " +
                 why);
        return false;
      }
    }
    return true;
  }

  static double Wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

  static bool IsSnap(const FootstepWaypoint& a, const FootstepWaypoint& b) {
    const FootPose& pa = b.pivot == Foot::kLeft ? a.left : a.right;
    const FootPose& pb = b.pivot == Foot::kLeft ? b.left : b.right;
    return std::hypot(pa.x - pb.x, pa.y - pb.y) > 0.015 || std::abs(Wrap(pa.yaw - pb.yaw)) > 0.05;
  }

  // Whether the walking controller reaches `active` from `pivot` (its limits in
  // controllers/walking_controller.h, WalkingConfig, with a margin; the planner may not include
  // controllers/). `left`: the active foot is the left one.
  static bool StepReaches(const FootPose& pivot, const FootPose& active, const FootPose& before,
                          bool left) {
    const double c = std::cos(pivot.yaw), s = std::sin(pivot.yaw);
    const double dx = active.x - pivot.x, dy = active.y - pivot.y;
    const double fwd = c * dx + s * dy, lat = (left ? 1.0 : -1.0) * (-s * dx + c * dy);
    const double nominal = 0.22;
    return lat >= 0.16 && lat <= 0.36 && std::hypot(fwd, lat - nominal) <= 0.25 &&
           std::abs(Wrap(active.yaw - pivot.yaw)) <= 0.45 &&
           std::abs(Wrap(active.yaw - before.yaw)) <= 0.9 && std::abs(active.z - pivot.z) <= 0.02;
  }

  bool Shuffle(const FootstepWaypoint& from, const FootstepWaypoint& to,
               std::vector<FootstepWaypoint>* out, std::string* why) {
    constexpr double kShuffleTurn = 0.35, kShuffleShift = 0.12;
    if (std::abs(from.left.z - to.left.z) > 0.02 || std::abs(from.right.z - to.right.z) > 0.02) {
      *why = "the stance changes height";
      return false;
    }
    const double turn = Wrap(StanceHeading(to) - StanceHeading(from));
    const double shift = (StanceMid(to) - StanceMid(from)).norm();
    const int fewest = std::max({1, static_cast<int>(std::ceil(std::abs(turn) / kShuffleTurn)),
                                 static_cast<int>(std::ceil(shift / kShuffleShift))});
    // More, smaller parts where the fewest do not fit the walking controller's reach (a stance
    // moved sideways while it narrows).
    for (int n = fewest; n <= 3 * fewest; ++n) {
      std::vector<FootstepWaypoint> parts;
      why->clear();
      if (ShuffleIn(n, from, to, &parts, why)) {
        out->insert(out->end(), parts.begin(), parts.end());
        return true;
      }
    }
    return false;
  }

  static Eigen::Vector2d StanceMid(const FootstepWaypoint& w) {
    return Eigen::Vector2d(0.5 * (w.left.x + w.right.x), 0.5 * (w.left.y + w.right.y));
  }
  static double StanceHeading(const FootstepWaypoint& w) {
    return std::atan2(std::sin(w.left.yaw) + std::sin(w.right.yaw),
                      std::cos(w.left.yaw) + std::cos(w.right.yaw));
  }
  static double StanceWidth(const FootstepWaypoint& w) {
    return std::hypot(w.left.x - w.right.x, w.left.y - w.right.y);
  }

  // The shuffle of `Shuffle` in `n` equal parts of the stance's midpoint, heading and width (the
  // width too: jumping to the last width in the first part can ask for a step narrower or wider
  // than the walking controller takes).
  bool ShuffleIn(int n, const FootstepWaypoint& from, const FootstepWaypoint& to,
                 std::vector<FootstepWaypoint>* out, std::string* why) {
    const Eigen::Vector2d m0 = StanceMid(from), m1 = StanceMid(to);
    const double h0 = StanceHeading(from), turn = Wrap(StanceHeading(to) - h0);
    const double w0 = StanceWidth(from), w1 = StanceWidth(to);
    FootstepWaypoint now = from;
    for (int k = 1; k <= n; ++k) {
      FootstepWaypoint goal = to;
      if (k < n) {
        const double t = static_cast<double>(k) / n;
        const Eigen::Vector2d m = m0 + t * (m1 - m0);
        const double h = h0 + t * turn;
        const Eigen::Vector2d side(-std::sin(h), std::cos(h));
        const double width = w0 + t * (w1 - w0);
        goal.left = {m.x() + 0.5 * width * side.x(), m.y() + 0.5 * width * side.y(), to.left.z, h};
        goal.right = {m.x() - 0.5 * width * side.x(), m.y() - 0.5 * width * side.y(), to.right.z,
                      h};
      }
      // The foot that opens the stance first: the right one turning right, else the one on the
      // side the stance moves to; the other order if that one does not reach.
      const Eigen::Vector2d d = StanceMid(goal) - StanceMid(now);
      const Eigen::Vector2d left_dir(-std::sin(h0), std::cos(h0));
      bool left_first = std::abs(turn) > 1e-3 ? turn > 0 : d.dot(left_dir) >= 0;
      bool placed = false;
      for (int order = 0; order < 2 && !placed; ++order, left_first = !left_first) {
        FootstepWaypoint a = now, b;
        (left_first ? a.left : a.right) = left_first ? goal.left : goal.right;
        a.pivot = left_first ? Foot::kRight : Foot::kLeft;
        b = a;
        (left_first ? b.right : b.left) = left_first ? goal.right : goal.left;
        b.pivot = left_first ? Foot::kLeft : Foot::kRight;
        const bool reach =
            StepReaches(left_first ? now.right : now.left, left_first ? a.left : a.right,
                        left_first ? now.left : now.right, left_first) &&
            StepReaches(left_first ? a.left : a.right, left_first ? b.right : b.left,
                        left_first ? a.right : a.left, !left_first);
        if (!reach || !StanceValid(a, why) || !StanceValid(b, why)) continue;
        out->push_back(a);
        out->push_back(b);
        now = b;
        placed = true;
      }
      if (!placed) {
        if (why->empty()) *why = "part " + std::to_string(k) + " of " + std::to_string(n) +
                                 ": no step order within the walking controller's reach";
        return false;
      }
    }
    return true;
  }

  // Both soles on a face at their height, and the standing posture there valid.
  bool StanceValid(const FootstepWaypoint& w, std::string* why) {
    for (const FootPose* f : {&w.left, &w.right}) {
      const auto z = world_.SupportHeightAt(f->x, f->y, 0.0, f->z + 0.05);
      if (!z || std::abs(*z - f->z) > 0.02) {
        *why = "a sole off its face";
        return false;
      }
    }
    const std::optional<BodyPose> pose =
        StandPostureAt(body_, SolePose(w.left), SolePose(w.right), why);
    if (!pose) return false;
    const ValidityReport v = validity_.Check(*pose, LimbContacts::Feet());
    if (!v.ok) {
      *why = v.message;
      return false;
    }
    return true;
  }

  // A ladder segment: the mount when it follows standing (full-body reach, then the grasp that
  // seats the hands), then the phase-1 grasps made executable
  // (planner/fullbody/ladder_mounting.h). Remembers the last grasp for the dismount.
  bool Ladder(const std::vector<LadderGrasp>& grasps, std::optional<Representation> previous,
              const std::optional<FootstepWaypoint>& stance, const std::string& where,
              TrackingResult* result) {
    std::string why;
    std::optional<LadderGrasp> holding;
    std::vector<LadderGrasp> out;
    if (previous == Representation::kLadder && ladder_holding_) {
      holding = ladder_holding_;
    } else if (previous == Representation::kBiped && stance) {
      std::optional<LadderMotion> mount =
          ladder_.Mount(SolePose(stance->left), SolePose(stance->right), grasps.front(), &why);
      ++result->candidates_tried;
      if (!mount) {
        Fail(result, TrackingStatus::kFailed, where + ": " + why);
        return false;
      }
      Emit(mount->reach, result);
      out = mount->grasps;
      holding = out.back();
    } else {
      Fail(result, TrackingStatus::kLadderNotTracked,
           where + ": a ladder is mounted only from standing at its foot (not from " +
               (previous ? ToString(*previous) : "the start") + ")");
      return false;
    }
    if (OutOfTime()) {
      Fail(result, TrackingStatus::kTimeLimit, where + ": out of time");
      return false;
    }
    std::optional<LadderMotion> climb = ladder_.Climb(*holding, grasps, &why);
    if (!climb) {
      Fail(result, TrackingStatus::kFailed, where + ": " + why);
      return false;
    }
    out.insert(out.end(), climb->grasps.begin(), climb->grasps.end());
    ladder_holding_ = out.back();
    result->path.AppendWaypoints(out, true);
    ++result->motions;
    return true;
  }

  // Ladder -> standing at `first`'s stance on the platform behind it: the dismount's grasps.
  bool Dismount(const FootstepWaypoint& first, const std::string& where, TrackingResult* result) {
    if (!ladder_holding_) {
      Fail(result, TrackingStatus::kFailed, where + ": no ladder grasp to dismount from");
      return false;
    }
    if (OutOfTime()) {
      Fail(result, TrackingStatus::kTimeLimit, where + ": out of time");
      return false;
    }
    std::string why;
    ++result->candidates_tried;
    std::optional<LadderMotion> off =
        ladder_.Dismount(*ladder_holding_, SolePose(first.left), SolePose(first.right), &why);
    if (!off) {
      Fail(result, TrackingStatus::kFailed, where + ": " + why);
      return false;
    }
    result->path.AppendWaypoints(off->grasps, true);
    ++result->motions;
    ladder_holding_.reset();
    const LadderGrasp& last = off->grasps.back();
    dismounted_ = ladder_.PoseFor(last, ladder_.TorsoPoseFor(last));
    return true;
  }

  const WorldModel& world_;
  WholeBody body_;
  FullBodyValidity validity_;
  LadderMounting ladder_;
  FullBodyRepresentation fullbody_;
  std::optional<LadderGrasp> ladder_holding_;
  std::optional<BodyPose> dismounted_;  // the pose a dismount ended in, until the next steps
  TrackingOptions options_;
  // Resumable state between TrackNext() calls.
  const HybridPath* in_ = nullptr;
  std::size_t next_ = 0;
  bool done_ = true;
  TrackingResult result_;
  std::optional<FootstepWaypoint> stance_;  // the robot's last biped state, while standing
  Representation previous_ = Representation::kBiped;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

nlohmann::json TrackingStatsJson(const TrackingResult& r) {
  return {{"status", ToString(r.status)},
          {"message", r.message},
          {"time", r.time},
          {"motions", r.motions},
          {"candidates_tried", r.candidates_tried},
          {"fullbody_waypoints", r.fullbody_waypoints},
          {"fullbody_searches", r.fullbody_searches},
          {"fullbody_expansions", r.fullbody_expansions},
          {"experience_edges", r.experience_edges},
          {"snaps_tried", r.snaps_tried},
          {"snaps_taken", r.snaps_taken}};
}

TrackingResult TrackPath(const HybridPath& phase1, const WorldModel& world, const RobotModel& robot,
                         const TrackingOptions& options) {
  Tracker tracker(world, robot, options);
  return tracker.Run(phase1);
}

struct IncrementalTracker::Impl {
  Impl(HybridPath in, const WorldModel& world, const RobotModel& robot,
       const TrackingOptions& options)
      : phase1(std::move(in)), tracker(world, robot, options) {
    tracker.Begin(phase1);
  }
  HybridPath phase1;  // the tracker points into it
  Tracker tracker;
};

IncrementalTracker::IncrementalTracker(HybridPath phase1, const WorldModel& world,
                                       const RobotModel& robot, const TrackingOptions& options)
    : impl_(std::make_unique<Impl>(std::move(phase1), world, robot, options)) {}
IncrementalTracker::~IncrementalTracker() = default;
bool IncrementalTracker::done() const { return impl_->tracker.done(); }
void IncrementalTracker::TrackNext() { impl_->tracker.TrackNext(); }
int IncrementalTracker::next_segment() const { return impl_->tracker.next_segment(); }
int IncrementalTracker::num_segments() const {
  return static_cast<int>(impl_->phase1.segments.size());
}
const TrackingResult& IncrementalTracker::result() const { return impl_->tracker.result(); }

}  // namespace hmp::planner
