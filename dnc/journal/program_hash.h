#pragma once
// SHA-256 of a program file (OpenSSL EVP), read in 64 KiB pieces so any size takes constant memory, and the
// journal's record check (zlib's CRC-32).
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace dnc {

struct FileDigest {
  std::uintmax_t size_bytes = 0;
  std::string sha256_hex;  // 64 lowercase hex digits
};

/// Hashes the file at `path`; throws InputError "<path>: <reason>" when it cannot be read.
FileDigest sha256_file(const std::filesystem::path& path);

/// CRC-32 (IEEE 802.3, zlib's) of `bytes`: the journal's per-record check.
std::uint32_t crc32(std::string_view bytes);

}  // namespace dnc
