#include "common/profile_text.h"

#include <algorithm>

#include "common/error.h"

namespace common {

std::string with_toml_value(std::string toml, const std::string& key, const std::string& value) {
  const std::string setting = key + " = ";
  bool found = false;
  for (std::size_t at = 0; at < toml.size();) {
    const std::size_t end = std::min(toml.find('\n', at), toml.size());
    if (toml.compare(at, setting.size(), setting) == 0) {
      toml.replace(at, end - at, setting + value);
      found = true;
      at += setting.size() + value.size() + 1;
    } else {
      at = end + 1;
    }
  }
  if (!found) throw RuntimeError("no line sets " + key + " in the profile");
  return toml;
}

}  // namespace common
