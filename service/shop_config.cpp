#include "service/shop_config.h"

#include <sys/stat.h>

#include <fstream>
#include <set>

#include "common/error.h"
#include "common/port_profile.h"
#include "common/profile_locator.h"
#include "common/profile_reader.h"

namespace service {
namespace {

namespace fs = std::filesystem;

fs::path beside(const fs::path& config, const std::string& path) {
  const fs::path p(path);
  return p.is_absolute() ? p : config.parent_path() / p;
}

// A profile NAME stays a name; a PATH is taken relative to the config file.
fs::path profile_file(common::ProfileReader& r, const std::string& key, common::ProfileKind kind,
                      const fs::path& config, const std::string& fallback) {
  std::string value = r.string_or(key, fallback);
  const bool is_path = value.find('/') != std::string::npos || value.ends_with(".toml");
  if (is_path) value = beside(config, value).string();
  try {
    return common::locate_profile(kind, value);
  } catch (const common::InputError& e) {
    r.fail(key, e.what());
  }
}

bool valid_name(const std::string& name) {
  if (name.empty() || name.size() > 32) return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-')) return false;
  return true;
}

}  // namespace

void parse_listen(const std::string& text, const std::string& what, std::string& host, std::uint16_t& port) {
  const std::size_t colon = text.rfind(':');
  const std::string digits = colon == std::string::npos ? "" : text.substr(colon + 1);
  std::string h = colon == std::string::npos ? "" : text.substr(0, colon);
  if (h.size() > 2 && h.front() == '[' && h.back() == ']') h = h.substr(1, h.size() - 2);
  if (h.empty() || digits.empty() || digits.size() > 5 || digits.find_first_not_of("0123456789") != std::string::npos ||
      std::stoi(digits) > 65535) {
    throw common::InputError(what + ": '" + text + "' is not HOST:PORT (PORT 0..65535, 0: any free one)");
  }
  host = h;
  port = static_cast<std::uint16_t>(std::stoi(digits));
}

ShopConfig load_shop_config(const fs::path& given) {
  const fs::path file = fs::absolute(given);
  common::ProfileReader r(given);
  ShopConfig c;
  c.file = file;
  const std::string origin = file.string();
  parse_listen(r.string_or("service.listen", "127.0.0.1:8680"), origin + ": service.listen", c.service.listen_host,
               c.service.listen_port);
  c.service.token_file = beside(file, r.string("service.token_file"));
  c.service.data_dir = beside(file, r.string("service.data_dir"));
  c.service.max_upload_bytes =
      static_cast<std::uint64_t>(r.number_or("service.max_upload_mb", 64, 0.001, 4096) * (1 << 20));
  const std::size_t count = r.table_count("machine");
  if (count == 0) r.fail("machine", "no [[machine]]: the service needs at least one");
  std::set<std::string> names;
  for (std::size_t i = 0; i < count; ++i) {
    const std::string k = "machine[" + std::to_string(i) + "].";
    MachineEntry m;
    m.name = r.string(k + "name");
    if (!valid_name(m.name)) r.fail(k + "name", "'" + m.name + "': 1 to 32 letters, digits, '_' or '-'");
    if (!names.insert(m.name).second) r.fail(k + "name", "'" + m.name + "' is the name of another machine");
    m.port = r.string(k + "port");
    if (m.port.empty()) r.fail(k + "port", "empty: a tty path, tcp://HOST:PORT or rfc2217://HOST:PORT");
    m.baud = static_cast<int>(r.integer_or(k + "baud", 0, 0, 115200));
    if (m.baud != 0 && !common::is_standard_baud(m.baud))
      r.fail(k + "baud", std::to_string(m.baud) + " is not a standard rate");
    m.port_profile = profile_file(r, k + "port_profile", common::ProfileKind::Port, file, "802d-default");
    m.profile = profile_file(r, k + "profile", common::ProfileKind::Machine, file, "siemens-802d");
    c.machines.push_back(std::move(m));
  }
  r.finish();
  return c;
}

std::string read_token(const fs::path& token_file) {
  struct stat st {};
  if (::stat(token_file.c_str(), &st) != 0)
    throw common::InputError(token_file.string() + ": cannot read the token file");
  if ((st.st_mode & 077) != 0)
    throw common::InputError(token_file.string() + ": the token file is readable by others: chmod 600 it");
  std::ifstream in(token_file);
  std::string token;
  std::getline(in, token);
  while (!token.empty() && (token.back() == '\r' || token.back() == ' ' || token.back() == '\t')) token.pop_back();
  if (token.size() < 16) throw common::InputError(token_file.string() + ": the token must be at least 16 characters");
  return token;
}

}  // namespace service
