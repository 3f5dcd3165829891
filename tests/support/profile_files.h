#pragma once
// Bundled profiles with some values changed, written to a test's temporary folder: a control whose reload
// buffer or data timeout its owner set, a port that starts with XON. Header-only (string work only).
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "common/profile_text.h"
#include "support/pty_sim.h"
#include "support/temp_dir.h"

namespace test_support {

/// config/<relative> of the source tree with `values` (key, value) set, written as `dir`/`name`; its path.
inline std::string bundled_profile_with(const TempDir& dir, const std::string& relative,
                                        const std::vector<std::pair<std::string, std::string>>& values,
                                        const std::string& name) {
  std::string toml = slurp(std::string(SPIRALDNC_SOURCE_DIR) + "/config/" + relative);
  for (const auto& [key, value] : values) toml = common::with_toml_value(toml, key, value);  // throws: no such key
  return dir.write(name, toml).string();
}

}  // namespace test_support
