#pragma once
// JSON form of a HybridPath ("format": "hmp.hybrid_path", "version": 1). Field reference:
// docs/hybrid_path.md, schema: docs/hybrid_path.schema.json.
//
// Both directions keep the invariant "a file holds a valid path": writers refuse a path that
// ValidatePath rejects (JSON cannot hold NaN or inf anyway), readers validate what they read.
// Every failure throws PathFormatError. Doubles round-trip exactly (shortest round-trip form).

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "planner/path/hybrid_path.h"

namespace hmp::planner {

inline constexpr const char* kPathFormatName = "hmp.hybrid_path";
inline constexpr int kPathFormatVersion = 1;

// what() reads "<source>: <field>: <problem>", e.g.
// "run.json: segments[2].waypoints[5].left.yaw: missing required field (number)".
// source is the file name, or "<string>" / "<json>" for in-memory input; field is a JSON path
// ("segments[2].waypoints[5].left.yaw"), empty for problems with the whole document.
class PathFormatError : public std::runtime_error {
 public:
  PathFormatError(std::string source, std::string field, std::string problem);

  const std::string& source() const { return source_; }
  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string source_;
  std::string field_;
  std::string problem_;
};

// Conversions between a path and a JSON document. source only labels error messages.
nlohmann::json PathToJson(const HybridPath& path);
HybridPath PathFromJson(const nlohmann::json& document, const std::string& source = "<json>");

// Text form, two-space indented, with a trailing newline.
std::string PathToString(const HybridPath& path);
HybridPath PathFromString(const std::string& text, const std::string& source = "<string>");

// Files. Load names the file in every error, including "cannot open".
HybridPath LoadPathFile(const std::string& filename);
void SavePathFile(const std::string& filename, const HybridPath& path);

}  // namespace hmp::planner
