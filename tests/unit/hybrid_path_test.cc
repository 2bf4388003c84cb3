#include "planner/path/hybrid_path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <string>

#include "planner/path/path_json.h"

namespace hmp::planner {
namespace {

using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

FootstepWaypoint Step(double x, Foot pivot) {
  FootstepWaypoint step;
  step.left = {x, 0.1, 0.0, 0.05};
  step.right = {x + 0.12, -0.1, 0.0, -0.05};
  step.pivot = pivot;
  return step;
}

CrawlPose Crawl(double x) { return {x, 0.2, 0.45, M_PI / 4}; }

LadderGrasp Grasp(double z) {
  LadderGrasp grasp;
  for (int limb = 0; limb < kNumLimbs; ++limb) {
    grasp.targets[limb].position = {1.5 + 0.01 * limb, limb % 2 ? -0.2 : 0.2, z + 0.3 * limb};
    grasp.targets[limb].orientation = Eigen::Quaterniond(
        Eigen::AngleAxisd(0.3 * limb + 0.1, Eigen::Vector3d(1, 2, 3).normalized()));
  }
  grasp.hooked = {true, false, true, true};
  return grasp;
}

FullBodyWaypoint Body(double seed) {
  FullBodyWaypoint body;
  body.root = {seed, -0.25, 0.9, 0.01, -0.02, 1.0 / 3.0};
  for (int i = 0; i < kNumLimbJoints; ++i) body.joints[i] = std::sin(seed + i) * 1.7;
  return body;
}

// One segment of each type, with doubles that a lossy printer would change.
HybridPath SamplePath() {
  HybridPath path;
  path.metadata.world_file = "worlds/mixed.xml";
  path.metadata.goal_name = "goal_top";
  path.metadata.planner_info = {{"planner", "mr_mha_star"}, {"expansions", 1234}, {"w", 2.5}};
  path.AppendWaypoints(
      std::vector<FootstepWaypoint>{Step(0.0, Foot::kLeft), Step(0.1, Foot::kRight)}, true);
  path.AppendWaypoints(std::vector<FootstepWaypoint>{Step(0.3, Foot::kLeft)}, false);
  path.AppendWaypoints(std::vector<CrawlPose>{Crawl(1.0), Crawl(1.1)}, true);
  path.AppendWaypoints(std::vector<LadderGrasp>{Grasp(0.3), Grasp(0.6)}, true);
  FullBodyWaypoint tricky = Body(0.5);
  tricky.joints[0] = 0.1;
  tricky.joints[1] = 1e-300;
  tricky.joints[2] = 5e-324;  // smallest denormal
  tricky.joints[3] = -0.0;
  tricky.joints[4] = std::nextafter(1.0, 2.0);
  tricky.joints[5] = 123456789.123456789;
  tricky.joints[6] = -M_PI;
  tricky.joints[7] = 1.0;  // integral value: must stay a double
  tricky.duration = 0.35;
  path.AppendWaypoints(std::vector<FullBodyWaypoint>{Body(0.0), tricky}, true);
  return path;
}

bool BitwiseEqual(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

// --------------------------------------------------------------------------------------------
// Types, helpers, merging.

TEST(HybridPathTest, RepresentationNamesRoundTrip) {
  const std::vector<std::pair<Representation, std::string>> expected = {
      {Representation::kBiped, "biped"},
      {Representation::kCrawl, "crawl"},
      {Representation::kLadder, "ladder"},
      {Representation::kFullBody, "fullbody"}};
  for (const auto& [representation, name] : expected) {
    EXPECT_EQ(ToString(representation), name);
    EXPECT_EQ(ParseRepresentation(name), representation);
  }
  EXPECT_FALSE(ParseRepresentation("Biped"));
  EXPECT_FALSE(ParseRepresentation("full_body"));
  EXPECT_FALSE(ParseRepresentation(""));
  EXPECT_EQ(ParseFoot("left"), Foot::kLeft);
  EXPECT_EQ(ParseFoot("right"), Foot::kRight);
  EXPECT_FALSE(ParseFoot("both"));
}

TEST(HybridPathTest, SegmentRepresentationFollowsWaypointType) {
  EXPECT_EQ(Segment(std::vector<FootstepWaypoint>{}, true).representation(),
            Representation::kBiped);
  EXPECT_EQ(Segment(std::vector<CrawlPose>{}, true).representation(), Representation::kCrawl);
  EXPECT_EQ(Segment(std::vector<LadderGrasp>{}, true).representation(), Representation::kLadder);
  const Segment body(std::vector<FullBodyWaypoint>{Body(0), Body(1)}, false);
  EXPECT_EQ(body.representation(), Representation::kFullBody);
  EXPECT_TRUE(body.Holds<FullBodyWaypoint>());
  EXPECT_FALSE(body.Holds<CrawlPose>());
  EXPECT_EQ(body.size(), 2u);
  EXPECT_EQ(body.As<FullBodyWaypoint>()[1], Body(1));
  EXPECT_THROW(body.As<CrawlPose>(), std::bad_variant_access);
  EXPECT_EQ(WaypointTraits<LadderGrasp>::kRepresentation, Representation::kLadder);
}

TEST(HybridPathTest, CountsAndModes) {
  const HybridPath path = SamplePath();
  EXPECT_EQ(path.segments.size(), 5u);
  EXPECT_EQ(path.TotalWaypointCount(), 9u);
  EXPECT_EQ(path.Modes(),
            (std::vector<std::string>{"biped", "biped", "crawl", "ladder", "fullbody"}));
  EXPECT_FALSE(path.AllExecutable());
  EXPECT_TRUE(ValidatePath(path).ok()) << ValidatePath(path).message();
}

TEST(HybridPathTest, AppendMergesOnlySameRepresentationAndExecutability) {
  HybridPath path;
  path.AppendWaypoints(std::vector<CrawlPose>{Crawl(0.0)}, true);
  path.AppendWaypoints(std::vector<CrawlPose>{Crawl(0.1), Crawl(0.2)}, true);
  ASSERT_EQ(path.segments.size(), 1u);
  EXPECT_EQ(path.segments[0].As<CrawlPose>(),
            (std::vector<CrawlPose>{Crawl(0.0), Crawl(0.1), Crawl(0.2)}));

  path.AppendWaypoints(std::vector<CrawlPose>{Crawl(0.3)}, false);  // executability differs
  ASSERT_EQ(path.segments.size(), 2u);
  path.AppendWaypoints(std::vector<FullBodyWaypoint>{Body(0)}, false);  // representation differs
  ASSERT_EQ(path.segments.size(), 3u);
  path.AppendSegment(Segment(std::vector<FullBodyWaypoint>{}, true));  // empty: no change
  path.AppendSegment(Segment(std::vector<LadderGrasp>{}, false));
  EXPECT_EQ(path.segments.size(), 3u);
  path.AppendSegment(Segment(std::vector<FullBodyWaypoint>{Body(1)}, false));
  ASSERT_EQ(path.segments.size(), 3u);
  EXPECT_EQ(path.segments[2].As<FullBodyWaypoint>(),
            (std::vector<FullBodyWaypoint>{Body(0), Body(1)}));
  EXPECT_EQ(path.TotalWaypointCount(), 6u);
}

TEST(HybridPathTest, AppendPathMergesAtTheSeamAndKeepsMetadata) {
  HybridPath running;
  running.metadata.goal_name = "goal_mid";
  running.AppendWaypoints(std::vector<FootstepWaypoint>{Step(0, Foot::kLeft)}, true);

  HybridPath partial;  // what one interleaved planning round hands over
  partial.metadata.goal_name = "ignored";
  partial.AppendWaypoints(std::vector<FootstepWaypoint>{Step(0.1, Foot::kRight)}, true);
  partial.AppendWaypoints(std::vector<CrawlPose>{Crawl(1)}, true);
  running.AppendPath(partial);

  EXPECT_EQ(running.Modes(), (std::vector<std::string>{"biped", "crawl"}));
  EXPECT_EQ(running.segments[0].size(), 2u);
  EXPECT_EQ(running.metadata.goal_name, "goal_mid");
}

// --------------------------------------------------------------------------------------------
// Validation.

TEST(HybridPathTest, ValidationRejectsEmptyPathAndEmptySegment) {
  HybridPath path;
  PathStatus status = ValidatePath(path);
  EXPECT_FALSE(status.ok());
  EXPECT_EQ(status.field(), "segments");

  path = SamplePath();
  path.segments[2].As<CrawlPose>().clear();  // AppendSegment would drop it; direct edits can't
  status = ValidatePath(path);
  EXPECT_FALSE(status);
  EXPECT_EQ(status.field(), "segments[2].waypoints");
  EXPECT_NE(status.message().find("segments[2].waypoints: is empty (crawl segment)"),
            std::string::npos)
      << status.message();
}

struct NonFiniteCase {
  std::function<void(HybridPath*)> corrupt;
  std::string field;
};

TEST(HybridPathTest, ValidationNamesSegmentWaypointAndFieldOfNonFiniteValues) {
  const std::vector<NonFiniteCase> cases = {
      {[](HybridPath* p) { p->segments[0].As<FootstepWaypoint>()[1].left.yaw = kNaN; },
       "segments[0].waypoints[1].left.yaw"},
      {[](HybridPath* p) { p->segments[1].As<FootstepWaypoint>()[0].right.z = -kInf; },
       "segments[1].waypoints[0].right.z"},
      {[](HybridPath* p) { p->segments[2].As<CrawlPose>()[1].x = kInf; },
       "segments[2].waypoints[1].x"},
      {[](HybridPath* p) { p->segments[3].As<LadderGrasp>()[1].targets[2].position.y() = kNaN; },
       "segments[3].waypoints[1].left_arm.position.y"},
      {[](HybridPath* p) { p->segments[3].As<LadderGrasp>()[0].targets[3].orientation.x() = kNaN; },
       "segments[3].waypoints[0].right_arm.orientation.x"},
      {[](HybridPath* p) { p->segments[4].As<FullBodyWaypoint>()[1].joints[17] = kNaN; },
       "segments[4].waypoints[1].joints[17]"},
      {[](HybridPath* p) { p->segments[4].As<FullBodyWaypoint>()[0].root.pitch = kNaN; },
       "segments[4].waypoints[0].root.pitch"},
      {[](HybridPath* p) { p->segments[4].As<FullBodyWaypoint>()[0].duration = kInf; },
       "segments[4].waypoints[0].duration"},
  };
  for (const NonFiniteCase& c : cases) {
    HybridPath path = SamplePath();
    c.corrupt(&path);
    const PathStatus status = ValidatePath(path);
    EXPECT_FALSE(status.ok()) << c.field;
    EXPECT_EQ(status.field(), c.field);
    EXPECT_EQ(status.message().rfind(c.field + ": is ", 0), 0u) << status.message();
    EXPECT_NE(status.message().find("finite"), std::string::npos) << status.message();
  }
}

TEST(HybridPathTest, ValidationRejectsNonUnitQuaternionAndNegativeDuration) {
  HybridPath path = SamplePath();
  path.segments[3].As<LadderGrasp>()[1].targets[0].orientation = Eigen::Quaterniond(1, 1, 0, 0);
  PathStatus status = ValidatePath(path);
  EXPECT_EQ(status.field(), "segments[3].waypoints[1].left_leg.orientation");
  EXPECT_NE(status.problem().find("norm"), std::string::npos);

  path = SamplePath();
  path.segments[4].As<FullBodyWaypoint>()[1].duration = -0.1;
  status = ValidatePath(path);
  EXPECT_EQ(status.field(), "segments[4].waypoints[1].duration");
}

// --------------------------------------------------------------------------------------------
// JSON round trip.

TEST(PathJsonTest, RoundTripOfAllFourSegmentTypesIsExact) {
  const HybridPath original = SamplePath();
  const std::string text = PathToString(original);
  const HybridPath back = PathFromString(text);
  EXPECT_EQ(back, original);

  // operator== says -0.0 == 0.0; check the bits as well, for every number of the full-body
  // segment.
  const auto& a = original.segments[4].As<FullBodyWaypoint>();
  const auto& b = back.segments[4].As<FullBodyWaypoint>();
  for (std::size_t w = 0; w < a.size(); ++w) {
    for (int j = 0; j < kNumLimbJoints; ++j) {
      EXPECT_TRUE(BitwiseEqual(a[w].joints[j], b[w].joints[j])) << w << " " << j;
    }
  }
  EXPECT_TRUE(std::signbit(b[1].joints[3]));
  EXPECT_FALSE(b[0].duration.has_value());
  // Writing again gives the same bytes: the format is stable.
  EXPECT_EQ(PathToString(back), text);
}

TEST(PathJsonTest, ManyRandomDoublesRoundTripBitExactly) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uniform(-10.0, 10.0);
  HybridPath path;
  std::vector<CrawlPose> poses;
  for (int i = 0; i < 2000; ++i) {
    poses.push_back({uniform(rng), uniform(rng) * 1e-7, uniform(rng) * 1e9, uniform(rng)});
  }
  path.AppendWaypoints(poses, true);
  const HybridPath back = PathFromString(PathToString(path));
  const auto& read = back.segments[0].As<CrawlPose>();
  ASSERT_EQ(read.size(), poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_TRUE(BitwiseEqual(read[i].x, poses[i].x));
    EXPECT_TRUE(BitwiseEqual(read[i].y, poses[i].y));
    EXPECT_TRUE(BitwiseEqual(read[i].z, poses[i].z));
    EXPECT_TRUE(BitwiseEqual(read[i].yaw, poses[i].yaw));
  }
}

TEST(PathJsonTest, FileRoundTrip) {
  const std::string filename = testing::TempDir() + "hybrid_path_test_roundtrip.json";
  const HybridPath original = SamplePath();
  SavePathFile(filename, original);
  EXPECT_EQ(LoadPathFile(filename), original);
  std::remove(filename.c_str());
}

TEST(PathJsonTest, DocumentHasStableReadableFieldNames) {
  const json document = PathToJson(SamplePath());
  EXPECT_EQ(document.at("format"), "hmp.hybrid_path");
  EXPECT_EQ(document.at("version"), 1);
  EXPECT_EQ(document.at("world"), "worlds/mixed.xml");
  EXPECT_EQ(document.at("goal"), "goal_top");
  EXPECT_EQ(document.at("planner").at("planner"), "mr_mha_star");
  const json& segments = document.at("segments");
  EXPECT_EQ(segments[0].at("representation"), "biped");
  EXPECT_EQ(segments[0].at("executable"), true);
  EXPECT_EQ(segments[0].at("waypoints")[1].at("pivot"), "right");
  EXPECT_EQ(segments[0].at("waypoints")[1].at("left").at("yaw"), 0.05);
  EXPECT_EQ(segments[2].at("waypoints")[0].at("yaw"), M_PI / 4);
  EXPECT_EQ(segments[3].at("waypoints")[0].at("left_arm").at("hooked"), true);
  EXPECT_EQ(segments[3].at("waypoints")[0].at("right_leg").at("hooked"), false);
  EXPECT_TRUE(segments[3].at("waypoints")[0].at("left_leg").at("orientation").contains("w"));
  EXPECT_EQ(segments[4].at("waypoints")[1].at("joints").size(), 28u);
  EXPECT_EQ(segments[4].at("waypoints")[1].at("duration"), 0.35);
  EXPECT_FALSE(segments[4].at("waypoints")[0].contains("duration"));
}

TEST(PathJsonTest, WritingAnInvalidPathThrowsAndWritesNothing) {
  HybridPath path = SamplePath();
  path.segments[2].As<CrawlPose>()[0].yaw = kNaN;
  try {
    PathToString(path);
    FAIL() << "expected PathFormatError";
  } catch (const PathFormatError& error) {
    EXPECT_EQ(error.field(), "segments[2].waypoints[0].yaw");
  }
  const std::string filename = testing::TempDir() + "hybrid_path_test_invalid.json";
  std::remove(filename.c_str());
  EXPECT_THROW(SavePathFile(filename, path), PathFormatError);
  EXPECT_FALSE(std::ifstream(filename).good());
}

// --------------------------------------------------------------------------------------------
// JSON errors. Each case corrupts a valid document and names the field the error must point at.

PathFormatError ReadError(const std::string& text) {
  try {
    PathFromString(text, "case.json");
  } catch (const PathFormatError& error) {
    return error;
  }
  ADD_FAILURE() << "no PathFormatError for:\n" << text;
  return PathFormatError("", "", "");
}

struct BadDocument {
  std::string name;
  std::function<void(json*)> corrupt;
  std::string field;
  std::string problem_contains;
};

TEST(PathJsonTest, MalformedDocumentsNameTheField) {
  const std::vector<BadDocument> cases = {
      {"unknown representation", [](json* d) { (*d)["segments"][2]["representation"] = "swim"; },
       "segments[2].representation", "unknown representation \"swim\""},
      {"missing foot yaw",
       [](json* d) { (*d)["segments"][0]["waypoints"][1]["left"].erase("yaw"); },
       "segments[0].waypoints[1].left.yaw", "missing required field"},
      {"missing segments", [](json* d) { d->erase("segments"); }, "segments",
       "missing required field"},
      {"missing executable", [](json* d) { (*d)["segments"][1].erase("executable"); },
       "segments[1].executable", "missing required field (a boolean)"},
      {"missing hook flag",
       [](json* d) { (*d)["segments"][3]["waypoints"][1]["right_arm"].erase("hooked"); },
       "segments[3].waypoints[1].right_arm.hooked", "missing"},
      {"missing limb", [](json* d) { (*d)["segments"][3]["waypoints"][0].erase("left_leg"); },
       "segments[3].waypoints[0].left_leg", "missing"},
      {"string for number", [](json* d) { (*d)["segments"][2]["waypoints"][0]["x"] = "1.0"; },
       "segments[2].waypoints[0].x", "expected a number, got string"},
      {"number for bool", [](json* d) { (*d)["segments"][0]["executable"] = 1; },
       "segments[0].executable", "expected a boolean, got number"},
      {"object for joints",
       [](json* d) { (*d)["segments"][4]["waypoints"][0]["joints"] = json::object(); },
       "segments[4].waypoints[0].joints", "expected an array, got object"},
      {"string joint", [](json* d) { (*d)["segments"][4]["waypoints"][0]["joints"][9] = "0.1"; },
       "segments[4].waypoints[0].joints[9]", "expected a number, got string"},
      {"segment not an object", [](json* d) { (*d)["segments"][1] = 3; }, "segments[1]",
       "expected an object, got number"},
      {"27 joints", [](json* d) { (*d)["segments"][4]["waypoints"][1]["joints"].erase(0); },
       "segments[4].waypoints[1].joints", "has 27 values, expected 28"},
      {"29 joints", [](json* d) { (*d)["segments"][4]["waypoints"][1]["joints"].push_back(0.0); },
       "segments[4].waypoints[1].joints", "has 29 values, expected 28"},
      {"null (NaN written by a lax writer)",
       [](json* d) { (*d)["segments"][3]["waypoints"][0]["left_arm"]["position"]["z"] = nullptr; },
       "segments[3].waypoints[0].left_arm.position.z", "got null"},
      {"NaN value put into the document",
       [](json* d) { (*d)["segments"][4]["waypoints"][0]["root"]["yaw"] = kNaN; },
       "segments[4].waypoints[0].root.yaw", "got null"},  // dump() writes NaN as null
      {"bad pivot", [](json* d) { (*d)["segments"][0]["waypoints"][0]["pivot"] = "both"; },
       "segments[0].waypoints[0].pivot", "\"left\" or \"right\""},
      {"unknown field", [](json* d) { (*d)["segments"][4]["waypoints"][0]["durration"] = 1.0; },
       "segments[4].waypoints[0].durration", "unknown field"},
      {"wrong format", [](json* d) { (*d)["format"] = "something.else"; }, "format",
       "expected \"hmp.hybrid_path\""},
      {"newer version", [](json* d) { (*d)["version"] = 2; }, "version", "understands version 1"},
      {"empty segment list", [](json* d) { (*d)["segments"] = json::array(); }, "segments",
       "is empty"},
      {"empty waypoint list", [](json* d) { (*d)["segments"][3]["waypoints"] = json::array(); },
       "segments[3].waypoints", "is empty (ladder segment)"},
      {"non-unit quaternion",
       [](json* d) { (*d)["segments"][3]["waypoints"][1]["left_leg"]["orientation"]["w"] = 3.0; },
       "segments[3].waypoints[1].left_leg.orientation", "norm"},
      {"planner info not an object", [](json* d) { (*d)["planner"] = "fast"; }, "planner",
       "expected an object"},
  };
  const json valid = PathToJson(SamplePath());
  for (const BadDocument& c : cases) {
    SCOPED_TRACE(c.name);
    json document = valid;
    c.corrupt(&document);
    const PathFormatError error = ReadError(document.dump(2));
    EXPECT_EQ(error.source(), "case.json");
    EXPECT_EQ(error.field(), c.field);
    EXPECT_NE(error.problem().find(c.problem_contains), std::string::npos) << error.what();
    EXPECT_EQ(std::string(error.what()), "case.json: " + c.field + ": " + error.problem());
  }
}

TEST(PathJsonTest, OverflowingNumberIsRejected) {
  std::string text = PathToString(SamplePath());
  const std::string needle = "\"yaw\": 0.7853981633974483";  // the first crawl pose's yaw
  const std::size_t at = text.find(needle);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, needle.size(), "\"yaw\": 1e999");
  const PathFormatError error = ReadError(text);
  EXPECT_EQ(error.field(), "");  // nlohmann names the literal, not its position
  EXPECT_NE(error.problem().find("invalid JSON: number overflow parsing '1e999'"),
            std::string::npos)
      << error.what();

  // An in-memory document can hold infinity; the reader names the field.
  json document = PathToJson(SamplePath());
  document["segments"][2]["waypoints"][0]["yaw"] = kInf;
  try {
    PathFromJson(document, "memory");
    FAIL() << "expected PathFormatError";
  } catch (const PathFormatError& error) {
    EXPECT_EQ(error.field(), "segments[2].waypoints[0].yaw");
    EXPECT_NE(error.problem().find("not finite"), std::string::npos) << error.what();
  }
}

TEST(PathJsonTest, InvalidJsonGivesLineAndColumn) {
  const PathFormatError error =
      ReadError("{\n  \"format\": \"hmp.hybrid_path\",\n  \"version\": ,\n}");
  EXPECT_EQ(error.field(), "");
  EXPECT_NE(error.problem().find("invalid JSON"), std::string::npos) << error.what();
  EXPECT_NE(error.problem().find("line 3, column 14"), std::string::npos) << error.what();
  EXPECT_EQ(std::string(error.what()).rfind("case.json: invalid JSON: ", 0), 0u) << error.what();

  const PathFormatError nan_literal = ReadError("{\"x\": NaN}");
  EXPECT_NE(nan_literal.problem().find("invalid JSON"), std::string::npos);
  const PathFormatError not_object = ReadError("[1, 2]");
  EXPECT_EQ(not_object.field(), "(document)");
}

TEST(PathJsonTest, UnreadableFileIsNamed) {
  const std::string missing = "/nonexistent/dir/plan.json";
  try {
    LoadPathFile(missing);
    FAIL() << "expected PathFormatError";
  } catch (const PathFormatError& error) {
    EXPECT_EQ(error.source(), missing);
    EXPECT_EQ(std::string(error.what()).rfind(missing + ": cannot open for reading", 0), 0u)
        << error.what();
  }
  EXPECT_THROW(LoadPathFile(testing::TempDir()), PathFormatError);  // a directory
  EXPECT_THROW(SavePathFile("/nonexistent/dir/out.json", SamplePath()), PathFormatError);
}

TEST(PathJsonTest, MinimalHandWrittenFileReads) {
  // Integers where doubles are expected, no metadata: what a person types in a test fixture.
  const HybridPath path = PathFromString(R"({
    "format": "hmp.hybrid_path", "version": 1,
    "segments": [{"representation": "crawl", "executable": true,
                  "waypoints": [{"x": 1, "y": 0, "z": 0.4, "yaw": 0}]}]})");
  ASSERT_EQ(path.segments.size(), 1u);
  EXPECT_EQ(path.segments[0].As<CrawlPose>()[0], (CrawlPose{1.0, 0.0, 0.4, 0.0}));
  EXPECT_EQ(path.metadata.world_file, "");
  EXPECT_TRUE(path.metadata.planner_info.is_object());
}

// --------------------------------------------------------------------------------------------
// Schema file.

json LoadJson(const std::string& filename) {
  std::ifstream in(filename);
  EXPECT_TRUE(in.good()) << filename;
  return json::parse(in);
}

TEST(PathSchemaTest, SchemaParsesAndNamesEveryRepresentation) {
  const json schema = LoadJson(std::string(HMP_SOURCE_DIR) + "/docs/hybrid_path.schema.json");
  EXPECT_EQ(schema.at("$schema"), "http://json-schema.org/draft-07/schema#");
  const json& names = schema.at("definitions").at("representation").at("enum");
  std::set<std::string> in_schema(names.begin(), names.end());
  std::set<std::string> in_code;
  for (int i = 0; i < kNumRepresentations; ++i) {
    in_code.insert(ToString(static_cast<Representation>(i)));
  }
  EXPECT_EQ(in_schema, in_code);
  // Each representation has a waypoint definition the segment rules point at.
  for (const std::string& name : in_code) {
    EXPECT_TRUE(schema.at("definitions").contains(name + "_waypoint")) << name;
  }
  const json& joints =
      schema.at("definitions").at("fullbody_waypoint").at("properties").at("joints");
  EXPECT_EQ(joints.at("minItems"), kNumLimbJoints);
  EXPECT_EQ(joints.at("maxItems"), kNumLimbJoints);
  EXPECT_EQ(schema.at("properties").at("format").at("const"), kPathFormatName);
}

TEST(PathSchemaTest, ExampleInTheDocsReads) {
  // The first ```json block of docs/hybrid_path.md is a complete file; keep it loadable.
  std::ifstream in(std::string(HMP_SOURCE_DIR) + "/docs/hybrid_path.md");
  ASSERT_TRUE(in.good());
  std::stringstream markdown;
  markdown << in.rdbuf();
  const std::string text = markdown.str();
  const std::string open = "```json\n";
  const std::size_t begin = text.find(open);
  ASSERT_NE(begin, std::string::npos);
  const std::size_t end = text.find("```", begin + open.size());
  ASSERT_NE(end, std::string::npos);
  const HybridPath path =
      PathFromString(text.substr(begin + open.size(), end - begin - open.size()), "hybrid_path.md");
  EXPECT_EQ(path.Modes(), (std::vector<std::string>{"biped", "crawl", "ladder", "fullbody"}));
}

}  // namespace
}  // namespace hmp::planner
