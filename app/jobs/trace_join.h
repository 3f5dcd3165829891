#pragma once
// Joins the simulators' traces of one job (a first send and its resumes) into one CSV with one header, in
// execution order, so verification sees every move the machine made, re-entry moves included.
#include <filesystem>
#include <vector>

namespace app {

/// Writes `parts` (each `block,x,y,z,feed_mm_min` with its header; a missing part counts as empty: the
/// simulator executed nothing) to `joined` atomically. RuntimeError when a part's header is not the trace's.
void join_traces(const std::vector<std::filesystem::path>& parts, const std::filesystem::path& joined);

}  // namespace app
