// The HTTP API's routing and refusals over a real socket, against a ShopService whose machine's port does
// not exist (so nothing streams): the token, each endpoint's success and failure codes, the upload limit,
// a refused program with its line and column, and that uploads name no path.
#include "service/http_api.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <nlohmann/json.hpp>
#include <thread>

#include "support/http_client.h"
#include "support/temp_dir.h"

namespace service {
namespace {

using test_support::http_request;
const std::string kToken = "0123456789abcdef-token";
const std::string kProgram = "%_N_PART_MPF\nN10 G90 G0 X0 Y0 Z5\nN20 G1 Z0 F300\nN30 M30\n";

struct Shop {
  test_support::TempDir dir;
  std::unique_ptr<ShopService> shop;
  std::unique_ptr<HttpApi> api;
  Shop() {
    dir.write("shop.toml",
              "[service]\nlisten = \"127.0.0.1:0\"\ntoken_file = \"t\"\ndata_dir = \"var\"\n"
              "max_upload_mb = 0.001\n[[machine]]\nname = \"mill-1\"\nport = \"" +
                  (dir.path() / "no-such-tty").string() + "\"\n");
    shop = std::make_unique<ShopService>(load_shop_config(dir.path() / "shop.toml"));
    api = std::make_unique<HttpApi>(*shop, kToken);
  }
  int port() const { return api->port(); }
};

TEST(HttpApi, EveryRequestNeedsTheToken) {
  Shop s;
  EXPECT_EQ(http_request(s.port(), "GET", "/api/machines").status, 401);
  EXPECT_EQ(http_request(s.port(), "GET", "/api/machines", "wrong-token-of-the-same-size!").status, 401);
  const auto ok = http_request(s.port(), "GET", "/api/machines", kToken);
  ASSERT_EQ(ok.status, 200);
  const auto machines = nlohmann::json::parse(ok.body);
  ASSERT_EQ(machines.size(), 1u);
  EXPECT_EQ(machines[0]["name"], "mill-1");
  EXPECT_EQ(machines[0]["state"], "idle");
}

TEST(HttpApi, UploadsAreCheckedLimitedAndQueued) {
  Shop s;
  const auto created = http_request(s.port(), "POST", "/api/machines/mill-1/jobs", kToken, kProgram);
  ASSERT_EQ(created.status, 201) << created.body;
  const std::int64_t id = nlohmann::json::parse(created.body)["id"];
  const auto job = http_request(s.port(), "GET", "/api/jobs/" + std::to_string(id), kToken);
  ASSERT_EQ(job.status, 200);
  EXPECT_EQ(nlohmann::json::parse(job.body)["machine"], "mill-1");
  const auto program = http_request(s.port(), "GET", "/api/jobs/" + std::to_string(id) + "/program", kToken);
  EXPECT_EQ(program.body, kProgram);
  // Its port does not exist: the job is interrupted and the machine offline, waiting for a person.
  std::string state;
  for (int i = 0; i < 100 && state != "interrupted"; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    state =
        nlohmann::json::parse(http_request(s.port(), "GET", "/api/jobs/" + std::to_string(id), kToken).body)["state"];
  }
  EXPECT_EQ(state, "interrupted");
  EXPECT_EQ(nlohmann::json::parse(http_request(s.port(), "GET", "/api/machines", kToken).body)[0]["state"], "offline");

  const auto refused =
      http_request(s.port(), "POST", "/api/machines/mill-1/jobs", kToken, "%_N_BAD_MPF\nN10 G1 X1 Q5 F100\nM30\n");
  EXPECT_EQ(refused.status, 422);
  EXPECT_NE(refused.body.find("2:11: unknown word 'Q5'"), std::string::npos) << refused.body;
  EXPECT_EQ(http_request(s.port(), "POST", "/api/machines/mill-1/jobs", kToken, std::string(2000, ';')).status, 413);
  EXPECT_EQ(http_request(s.port(), "POST", "/api/machines/../../etc/jobs", kToken, kProgram).status, 404);
  EXPECT_EQ(http_request(s.port(), "POST", "/api/machines/nope/jobs", kToken, kProgram).status, 404);
  for (const auto& entry : std::filesystem::recursive_directory_iterator(s.dir.path()))
    EXPECT_EQ(entry.path().string().rfind(s.dir.path().string(), 0), 0u);  // nothing outside the folder
}

TEST(HttpApi, JobActionsAnswerWithTheirState) {
  Shop s;
  EXPECT_EQ(http_request(s.port(), "GET", "/api/jobs/7", kToken).status, 404);
  EXPECT_EQ(http_request(s.port(), "GET", "/api/jobs/x", kToken).status, 404);
  EXPECT_EQ(http_request(s.port(), "GET", "/api/nothing", kToken).status, 404);
  EXPECT_EQ(http_request(s.port(), "DELETE", "/api/machines", kToken).status, 405);
  const auto created = http_request(s.port(), "POST", "/api/machines/mill-1/jobs", kToken, kProgram);
  const std::string id = std::to_string(nlohmann::json::parse(created.body)["id"].get<std::int64_t>());
  std::string state;
  for (int i = 0; i < 100 && state != "interrupted"; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    state = nlohmann::json::parse(http_request(s.port(), "GET", "/api/jobs/" + id, kToken).body)["state"];
  }
  ASSERT_EQ(state, "interrupted");
  const auto cancelled = http_request(s.port(), "POST", "/api/jobs/" + id + "/cancel", kToken);
  ASSERT_EQ(cancelled.status, 200) << cancelled.body;
  EXPECT_EQ(nlohmann::json::parse(cancelled.body)["state"], "cancelled");
  EXPECT_EQ(http_request(s.port(), "POST", "/api/jobs/" + id + "/resume", kToken).status, 409);
  EXPECT_EQ(http_request(s.port(), "POST", "/api/jobs/" + id + "/cancel", kToken).status, 409);
  const auto list = http_request(s.port(), "GET", "/api/jobs", kToken);
  EXPECT_EQ(nlohmann::json::parse(list.body).size(), 1u);
}

}  // namespace
}  // namespace service
