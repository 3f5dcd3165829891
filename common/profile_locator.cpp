#include "common/profile_locator.h"

#include <cstdlib>

#include "common/error.h"

namespace common {

std::filesystem::path config_dir() {
  if (const char* env = std::getenv("SPIRALDNC_CONFIG_DIR"); env && *env) return env;
  return SPIRALDNC_CONFIG_DIR;
}

std::filesystem::path data_dir() {
  if (const char* env = std::getenv("SPIRALDNC_DATA_DIR"); env && *env) return env;
  return SPIRALDNC_DATA_DIR;
}

const char* profile_folder(ProfileKind kind) {
  switch (kind) {
    case ProfileKind::Machine:
      return "machines";
    case ProfileKind::Port:
      return "ports";
    case ProfileKind::Tool:
      return "tools";
  }
  return "";
}

std::filesystem::path locate_profile(ProfileKind kind, const std::string& name_or_path) {
  if (name_or_path.empty()) throw InputError(std::string("empty ") + profile_folder(kind) + " profile name");
  const bool looks_like_path = name_or_path.find('/') != std::string::npos || name_or_path.ends_with(".toml");
  std::error_code ec;
  if (looks_like_path) {
    if (!std::filesystem::is_regular_file(name_or_path, ec)) throw InputError(name_or_path + ": no such profile file");
    return name_or_path;
  }
  const auto candidate = config_dir() / profile_folder(kind) / (name_or_path + ".toml");
  if (!std::filesystem::is_regular_file(candidate, ec))
    throw InputError("no " + std::string(profile_folder(kind)) + " profile named '" + name_or_path + "' (looked for " +
                     candidate.string() + ")");
  return candidate;
}

}  // namespace common
