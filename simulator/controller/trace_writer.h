#pragma once
// TraceWriter: the executed path as CSV, one row per executed motion block (its end point, tool tip, mm):
//   block,x,y,z,feed_mm_min
// feed_mm_min is the programmed feed; 0 for a rapid (as engine::Move has it). Rows are streamed to the file
// (constant memory); `spiraldnc verify` reads it back as the path that really ran.
#include <cstdio>
#include <filesystem>
#include <string>

#include "engine/core/vec3.h"

namespace simulator {

class TraceWriter {
 public:
  /// Creates/truncates `path` and writes the header; throws common::RuntimeError naming it on failure.
  explicit TraceWriter(const std::filesystem::path& path);
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  /// One executed motion block.
  void row(std::size_t block, const engine::Vec3& end_tip_mm, double feed_mm_per_min);
  /// Flushes to the file (at exit and on request); throws RuntimeError on a write error.
  void flush();
  std::size_t rows() const { return rows_; }

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  std::size_t rows_ = 0;
};

}  // namespace simulator
