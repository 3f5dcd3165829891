#pragma once
// The verification figures that `verify`'s report and `dryrun`'s verify.json block both carry, built once so
// a new figure reaches both.
#include <nlohmann/json.hpp>

#include "engine/verify/verify_run.h"

namespace app {

/// allowance, gouge tolerance, under-cut (max, p99, mean; along Z and along the normal), over-cut, within
/// allowance (along Z and along the normal), coverage, rapid-cut cells, grid_mm and seconds of `result`; where
/// the worst under-cut (along the normal) and over-cut cells are, as [x, y] or null.
nlohmann::json verify_stats_json(const engine::VerifyResult& result);

}  // namespace app
