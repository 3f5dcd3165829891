#include "engine/gcode/post_program.h"

#include <sstream>

#include "common/atomic_file.h"

namespace engine {
namespace {

// Streams the writer's output into an AtomicFileWriter in chunks (constant memory for large programs).
class AtomicStreamBuf : public std::streambuf {
 public:
  explicit AtomicStreamBuf(common::AtomicFileWriter& file) : file_(file) { setp(buffer_, buffer_ + sizeof buffer_); }
  ~AtomicStreamBuf() override = default;

 protected:
  int overflow(int c) override {
    sync();
    if (c != traits_type::eof()) {
      *pptr() = static_cast<char>(c);
      pbump(1);
    }
    return c == traits_type::eof() ? 0 : c;
  }
  int sync() override {
    file_.write(std::string_view(pbase(), static_cast<std::size_t>(pptr() - pbase())));
    setp(buffer_, buffer_ + sizeof buffer_);
    return 0;
  }

 private:
  common::AtomicFileWriter& file_;
  char buffer_[1 << 15];
};

PostResult run_post(const ToolPath& path, const PostSettings& settings, const MergeOptions& merge, std::ostream& out) {
  GcodeWriter writer(settings, out);
  PathMerger merger(writer, merge);
  path.replay(merger);
  PostResult result;
  result.report = writer.report();
  result.merge = merger.stats();
  return result;
}

}  // namespace

PostResult post_program(const ToolPath& path, const PostSettings& settings, const MergeOptions& merge,
                        const std::filesystem::path& program_file) {
  common::AtomicFileWriter file(program_file);
  PostResult result;
  {
    AtomicStreamBuf buf(file);
    std::ostream out(&buf);
    result = run_post(path, settings, merge, out);
    out.flush();
  }
  file.commit();
  return result;
}

std::string post_to_string(const ToolPath& path, const PostSettings& settings, const MergeOptions& merge,
                           PostResult* result) {
  std::ostringstream out;
  PostResult r = run_post(path, settings, merge, out);
  if (result) *result = r;
  return out.str();
}

}  // namespace engine
