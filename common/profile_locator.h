#pragma once
// Profiles are named by NAME (a file config/<kind>/<NAME>.toml) or by PATH (anything with a '/' or '.toml').
// The config folder is $SPIRALDNC_CONFIG_DIR when set, else the source tree's config/ (compiled in).
#include <filesystem>
#include <string>

namespace common {

enum class ProfileKind { Machine, Port, Tool };

/// The config folder in use (see above).
std::filesystem::path config_dir();

/// Resolves NAME|PATH to an existing file; throws InputError listing where it looked.
std::filesystem::path locate_profile(ProfileKind kind, const std::string& name_or_path);

/// The bundled data folder (sample meshes): $SPIRALDNC_DATA_DIR when set, else the source tree's data/.
std::filesystem::path data_dir();

/// "machines", "ports" or "tools".
const char* profile_folder(ProfileKind kind);

}  // namespace common
