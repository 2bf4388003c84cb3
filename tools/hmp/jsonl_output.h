#pragma once
// JSON Lines output of the batch commands (`hmp bench-controllers`, `hmp bench plan`): one record
// per line, written and flushed as soon as its run finishes, so a killed batch loses at most the
// runs in flight; `--resume` reads the records back and runs only the rest.

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/mujoco_model.h"

namespace hmp::cli {

// The records of a batch's JSON Lines file. A torn last line (no newline at the end of the file:
// the process died while writing it) is cut off the file and reported on stderr; its run is run
// again. Any other line that is not a JSON object is an InputError naming the file and line. A
// missing file holds no records.
inline std::vector<nlohmann::json> ReadResumableJsonl(const std::string& path,
                                                      const std::string& option) {
  namespace fs = std::filesystem;
  std::vector<nlohmann::json> records;
  if (!fs::exists(path)) return records;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw sim::InputError(option + " " + path + ": cannot open for reading");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  size_t pos = 0;
  int line_number = 0;
  while (pos < text.size()) {
    const size_t end = text.find('\n', pos);
    ++line_number;
    if (end == std::string::npos) {  // torn tail
      std::fprintf(stderr, "%s %s: dropping an unfinished last line (%zu bytes) to run it again\n",
                   option.c_str(), path.c_str(), text.size() - pos);
      fs::resize_file(path, pos);
      break;
    }
    const std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    if (line.empty()) continue;
    nlohmann::json j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (!j.is_object()) {
      throw sim::InputError(option + " " + path + ":" + std::to_string(line_number) +
                            ": not a JSON object; fix or remove the line to resume");
    }
    records.push_back(std::move(j));
  }
  return records;
}

// Appends whole lines to a JSON Lines file, each with one write(2) and flushed to the kernel
// before Append returns (a kill after that loses nothing).
class JsonlWriter {
 public:
  // append: keep what the file holds (resume); else truncate it.
  JsonlWriter(const std::string& path, bool append, const std::string& option) : path_(path) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | (append ? O_APPEND : O_TRUNC), 0644);
    if (fd_ < 0) {
      throw sim::InputError(option + " " + path + ": cannot open for writing (" +
                            std::strerror(errno) + ")");
    }
  }
  ~JsonlWriter() {
    if (fd_ >= 0) ::close(fd_);
  }
  JsonlWriter(const JsonlWriter&) = delete;
  JsonlWriter& operator=(const JsonlWriter&) = delete;

  void Append(const nlohmann::json& record) {
    const std::string line = record.dump() + "\n";
    size_t written = 0;
    while (written < line.size()) {
      const ssize_t n = ::write(fd_, line.data() + written, line.size() - written);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) throw std::runtime_error("writing " + path_ + ": " + std::strerror(errno));
      written += static_cast<size_t>(n);
    }
  }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace hmp::cli
