#pragma once
// ShopConfig: the DNC service's configuration file (config/shop.toml is the commented example):
//
//   [service]   listen = "127.0.0.1:8680", token_file, data_dir, max_upload_mb
//   [[machine]] name, port (a tty, tcp://HOST:PORT or rfc2217://HOST:PORT), baud, port_profile, profile
//
// Paths (token_file, data_dir, profiles given as paths) are relative to the file's folder. Every error is
// one InputError line "<file>: <key>: <reason>" (exit 2), the key as "machine[2].baud".
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace service {

struct ServiceSettings {
  std::string listen_host = "127.0.0.1";  // loopback unless the shop opens it
  std::uint16_t listen_port = 8680;
  std::filesystem::path token_file;  // the bearer token, one line, mode 0600
  std::filesystem::path data_dir;    // the job database, programs and journals
  std::uint64_t max_upload_bytes = 64ull << 20;
};

struct MachineEntry {
  std::string name;                    // [A-Za-z0-9_-], 1..32 characters, unique
  std::string port;                    // as `stream --port` takes it
  int baud = 0;                        // 0: the port profile's
  std::filesystem::path port_profile;  // resolved file
  std::filesystem::path profile;       // resolved machine profile file
};

struct ShopConfig {
  std::filesystem::path file;
  ServiceSettings service;
  std::vector<MachineEntry> machines;
};

/// Reads and checks `file`: keys, ranges, unique names, profiles that exist. Throws InputError.
ShopConfig load_shop_config(const std::filesystem::path& file);

/// Splits "HOST:PORT" (PORT 0..65535, 0: any free one; [v6] allowed); throws InputError naming `what`.
void parse_listen(const std::string& text, const std::string& what, std::string& host, std::uint16_t& port);

/// The token in `token_file` (its first line, trimmed). Throws InputError when the file is missing, empty,
/// shorter than 16 characters, or readable by group or others (it must be mode 0600 or stricter).
std::string read_token(const std::filesystem::path& token_file);

}  // namespace service
