// The service's configuration: the bundled example reads, paths are taken from the file's folder, and each
// wrong key is one line naming the file, the key and the reason.
#include "service/shop_config.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

#include "common/error.h"
#include "support/temp_dir.h"

namespace service {
namespace {

const char* kGood =
    "[service]\nlisten = \"127.0.0.1:9000\"\ntoken_file = \"shop.token\"\ndata_dir = \"var\"\nmax_upload_mb = 2\n"
    "[[machine]]\nname = \"mill-1\"\nport = \"/dev/ttyUSB0\"\nbaud = 38400\n"
    "[[machine]]\nname = \"mill-2\"\nport = \"tcp://10.0.0.21:4001\"\nport_profile = \"802d-default\"\n";

std::string error_of(const test_support::TempDir& dir, const std::string& text) {
  const auto file = dir.write("shop.toml", text);
  try {
    load_shop_config(file);
  } catch (const common::InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(ShopConfig, TheBundledExampleReads) {
  const ShopConfig c = load_shop_config(std::string(SPIRALDNC_SOURCE_DIR) + "/config/shop.toml");
  ASSERT_EQ(c.machines.size(), 2u);
  EXPECT_EQ(c.machines[1].port.rfind("rfc2217://", 0), 0u);
  EXPECT_EQ(c.service.listen_port, 8680);
}

TEST(ShopConfig, PathsAreRelativeToTheFileAndProfilesResolve) {
  test_support::TempDir dir;
  const ShopConfig c = load_shop_config(dir.write("shop.toml", kGood));
  EXPECT_EQ(c.service.listen_host, "127.0.0.1");
  EXPECT_EQ(c.service.listen_port, 9000);
  EXPECT_EQ(c.service.token_file, dir.path() / "shop.token");
  EXPECT_EQ(c.service.data_dir, dir.path() / "var");
  EXPECT_EQ(c.service.max_upload_bytes, 2u << 20);
  ASSERT_EQ(c.machines.size(), 2u);
  EXPECT_EQ(c.machines[0].baud, 38400);
  EXPECT_EQ(c.machines[1].baud, 0);
  EXPECT_TRUE(std::filesystem::exists(c.machines[1].port_profile));
  EXPECT_TRUE(std::filesystem::exists(c.machines[0].profile));
}

TEST(ShopConfig, EachWrongKeyIsOneLineNamingIt) {
  test_support::TempDir dir;
  const std::string base = std::string(kGood);
  const auto replace = [&](const std::string& from, const std::string& to) {
    std::string s = base;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  EXPECT_NE(error_of(dir, replace("mill-2", "mill-1")).find("machine[1].name: 'mill-1' is the name of another machine"),
            std::string::npos);
  EXPECT_NE(error_of(dir, replace("\"mill-1\"", "\"mill 1\"")).find("machine[0].name"), std::string::npos);
  EXPECT_NE(error_of(dir, replace("baud = 38400", "baud = 38000")).find("machine[0].baud: 38000"), std::string::npos);
  EXPECT_NE(error_of(dir, replace("127.0.0.1:9000", "127.0.0.1")).find("service.listen"), std::string::npos);
  EXPECT_NE(error_of(dir, replace("port_profile = \"802d-default\"", "port_profile = \"nope\""))
                .find("machine[1].port_profile"),
            std::string::npos);
  EXPECT_NE(
      error_of(dir, replace("baud = 38400", "baud = 38400\nspeed = 2")).find(":10: machine[0].speed: unknown key"),
      std::string::npos)
      << error_of(dir, replace("baud = 38400", "baud = 38400\nspeed = 2"));
  EXPECT_NE(error_of(dir, "[service]\ntoken_file = \"t\"\ndata_dir = \"d\"\n").find("no [[machine]]"),
            std::string::npos);
  EXPECT_NE(
      error_of(dir, "machine = 3\n[service]\ntoken_file = \"t\"\ndata_dir = \"d\"\n").find("machine: must be tables"),
      std::string::npos);
}

TEST(ShopConfig, TheTokenFileMustBeTheOwnersAlone) {
  test_support::TempDir dir;
  const auto token = dir.write("shop.token", "0123456789abcdefXYZ\n");
  ::chmod(token.c_str(), 0644);
  EXPECT_THROW(read_token(token), common::InputError);
  ::chmod(token.c_str(), 0600);
  EXPECT_EQ(read_token(token), "0123456789abcdefXYZ");
  const auto short_token = dir.write("short.token", "abc\n");
  ::chmod(short_token.c_str(), 0600);
  EXPECT_THROW(read_token(short_token), common::InputError);
  EXPECT_THROW(read_token(dir.path() / "missing.token"), common::InputError);
}

}  // namespace
}  // namespace service
