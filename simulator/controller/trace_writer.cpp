#include "simulator/controller/trace_writer.h"

#include <cerrno>
#include <cstring>

#include "common/error.h"

namespace simulator {

TraceWriter::TraceWriter(const std::filesystem::path& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw common::RuntimeError("--trace " + path.string() + ": " + std::strerror(errno));
  std::fputs("block,x,y,z,feed_mm_min\n", file_);
}

TraceWriter::~TraceWriter() {
  if (file_) std::fclose(file_);
}

void TraceWriter::row(std::size_t block, const engine::Vec3& p, double feed_mm_per_min) {
  std::fprintf(file_, "%zu,%.4f,%.4f,%.4f,%.1f\n", block, p.x, p.y, p.z, feed_mm_per_min);
  ++rows_;
}

void TraceWriter::flush() {
  if (std::fflush(file_) != 0) throw common::RuntimeError("--trace " + path_.string() + ": " + std::strerror(errno));
}

}  // namespace simulator
