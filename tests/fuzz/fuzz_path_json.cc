// Fuzzes the hybrid path JSON reader (planner/path/path_json.h): every input is a path or a
// PathFormatError; a path read is valid, so it writes and reads back to the same text.

#include <cstddef>
#include <cstdint>
#include <string>

#include "planner/path/path_json.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  hmp::planner::HybridPath path;
  try {
    path = hmp::planner::PathFromString(text, "<fuzz>");
  } catch (const hmp::planner::PathFormatError&) {
    return 0;
  } catch (const std::exception& e) {
    hmp::fuzz::Finding("path_json", std::string("read threw a non-PathFormatError: ") + e.what());
  }
  try {
    const std::string written = hmp::planner::PathToString(path);
    const std::string again = hmp::planner::PathToString(hmp::planner::PathFromString(written));
    if (written != again) hmp::fuzz::Finding("path_json", "write/read/write is not stable");
  } catch (const std::exception& e) {
    hmp::fuzz::Finding("path_json", std::string("a path it read does not round-trip: ") + e.what());
  }
  return 0;
}
