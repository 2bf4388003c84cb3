#include "planner/adaptive/tracking.h"

#include <chrono>
#include <cmath>
#include <functional>
#include <optional>
#include <sstream>

#include "planner/fullbody/fullbody_validity.h"
#include "planner/fullbody/kneeling.h"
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

Isometry3d SolePose(const FootPose& f) { return PoseFromRpy(Vector3d(f.x, f.y, f.z), 0, 0, f.yaw); }

LimbContacts Shared(const LimbContacts& a, const LimbContacts& b) {
  LimbContacts c;
  for (int l = 0; l < kNumLimbs; ++l) {
    c.sole[l] = a.sole[l] && b.sole[l];
    c.hook[l] = a.hook[l] && b.hook[l];
  }
  return c;
}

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
  return out;
}

class Tracker {
 public:
  Tracker(const WorldModel& world, const RobotModel& robot, const TrackingOptions& options)
      : body_(robot), validity_(robot, world), options_(options),
        start_(std::chrono::steady_clock::now()) {}

  TrackingResult Run(const HybridPath& in) {
    TrackingResult result;
    result.path.metadata = in.metadata;
    std::optional<FootstepWaypoint> stance;  // the robot's last biped state, while standing
    Representation previous = Representation::kBiped;
    for (std::size_t i = 0; i < in.segments.size(); ++i) {
      const Segment& s = in.segments[i];
      const std::string where = "segments[" + std::to_string(i) + "] (" +
                                ToString(s.representation()) + ")";
      if (OutOfTime()) return Fail(&result, TrackingStatus::kTimeLimit, where + ": out of time");
      switch (s.representation()) {
        case Representation::kBiped: {
          const auto& steps = s.As<FootstepWaypoint>();
          if (i > 0 && previous == Representation::kCrawl) {
            if (!s.executable) {
              return Fail(&result, TrackingStatus::kFailed,
                          where + ": standing up straight onto stairs is not supported");
            }
            std::optional<BodyMotion> up = Generate<KneelParameters>(
                KneelCandidates(), std::nullopt, LimbContacts::AllFours(),
                [&](const KneelParameters& p, std::string* why) {
                  return StandUp(body_, SolePose(steps.front().left), SolePose(steps.front().right),
                                 p, why);
                },
                where + ": standing up", &result);
            if (!up) return result;
            Emit(*up, &result);
          } else if (i > 0 && previous == Representation::kLadder && !options_.pass_ladders) {
            return Fail(&result, TrackingStatus::kLadderNotTracked,
                        where + ": the ladder dismount has no full-body motion yet");
          }
          if (s.executable) {
            result.path.AppendSegment(s);
          } else {
            if (!stance) {
              return Fail(&result, TrackingStatus::kFailed,
                          where + ": footsteps that need full-body motion must follow a stance");
            }
            std::optional<BodyMotion> flight = Stairs(*stance, steps, where, &result);
            if (!flight) return result;
            Emit(*flight, &result);
          }
          stance = steps.back();
          break;
        }
        case Representation::kCrawl: {
          if (i > 0 && previous == Representation::kBiped) {
            if (!stance) return Fail(&result, TrackingStatus::kFailed, where + ": no stance to kneel from");
            std::string why;
            std::optional<BodyPose> standing =
                StandPostureAt(body_, SolePose(stance->left), SolePose(stance->right), &why);
            if (!standing) {
              return Fail(&result, TrackingStatus::kFailed,
                          where + ": no stand posture at the stance: " + why);
            }
            std::optional<BodyMotion> down = Generate<KneelParameters>(
                KneelCandidates(), *standing, LimbContacts::Feet(),
                [&](const KneelParameters& p, std::string* why) {
                  return KneelDown(body_, SolePose(stance->left), SolePose(stance->right), p, why);
                },
                where + ": kneeling down", &result);
            if (!down) return result;
            if (!CheckCrawlStart(*down, s.As<CrawlPose>().front(), where, &result)) return result;
            Emit(*down, &result);
          } else if (i > 0 && previous == Representation::kLadder && !options_.pass_ladders) {
            return Fail(&result, TrackingStatus::kLadderNotTracked,
                        where + ": the ladder dismount has no full-body motion yet");
          }
          result.path.AppendSegment(s);
          stance.reset();
          break;
        }
        case Representation::kLadder:
          if (!options_.pass_ladders) {
            return Fail(&result, TrackingStatus::kLadderNotTracked,
                        where + ": ladder mount, climb and dismount have no full-body tracking yet");
          }
          result.path.AppendSegment(s);
          stance.reset();
          break;
        case Representation::kFullBody:
          result.path.AppendSegment(s);
          stance.reset();
          break;
      }
      previous = s.representation();
    }
    result.status = TrackingStatus::kSuccess;
    result.time = Elapsed();
    return result;
  }

 private:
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
      if (r.ok) r = validity_.CheckMotion(before, m.poses[k], Shared(before_contacts, m.contacts[k]));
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
    std::optional<BodyPose> standing =
        StandPostureAt(body_, SolePose(from.left), SolePose(from.right), &why);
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
    return Generate<SteppingParameters>(SteppingCandidates(), *standing, LimbContacts::Feet(), make,
                                        where + ": full-body steps", result);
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

  WholeBody body_;
  FullBodyValidity validity_;
  TrackingOptions options_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

TrackingResult TrackPath(const HybridPath& phase1, const WorldModel& world, const RobotModel& robot,
                         const TrackingOptions& options) {
  Tracker tracker(world, robot, options);
  return tracker.Run(phase1);
}

}  // namespace hmp::planner
