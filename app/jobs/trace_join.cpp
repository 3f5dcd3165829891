#include "app/jobs/trace_join.h"

#include <fstream>
#include <string>

#include "common/atomic_file.h"
#include "common/error.h"

namespace app {

void join_traces(const std::vector<std::filesystem::path>& parts, const std::filesystem::path& joined) {
  static const std::string kHeader = "block,x,y,z,feed_mm_min";
  common::AtomicFileWriter out(joined);
  out.write(kHeader + "\n");
  for (const auto& part : parts) {
    std::ifstream in(part);
    if (!in) continue;
    std::string line;
    if (!std::getline(in, line)) continue;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line != kHeader) throw common::RuntimeError(part.string() + ": not a simulator trace (header '" + line + "')");
    while (std::getline(in, line))
      if (!line.empty()) out.write(line + "\n");
  }
  out.commit();
}

}  // namespace app
