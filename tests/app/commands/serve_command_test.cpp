// `spiraldnc serve` as a process against simulated machines (each its own simulator process on a pty):
// killed with SIGKILL while every machine streams and started again, each job is `interrupted` with its
// restart point, resumes to the end when asked, retract first, and the database checks whole; a machine
// whose control vanishes goes offline alone while the other finishes; the browser view in Chromium.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <nlohmann/json.hpp>
#include <thread>

#include "dnc/support/test_programs.h"
#include "service/job_store.h"
#include "support/http_client.h"
#include "support/pty_sim.h"
#include "support/temp_dir.h"

namespace {

using nlohmann::json;
using test_support::http_request;
const std::string kToken = "serve-test-token-0123456789";

class ServeProcess {
 public:
  ServeProcess(const std::string& config, const std::string& out) {
    pid_ = ::fork();
    if (pid_ == 0) {
      (void)::freopen(out.c_str(), "w", stdout);
      (void)::freopen((out + ".err").c_str(), "w", stderr);
      const std::string bin = test_support::spiraldnc_binary();
      ::execl(bin.c_str(), bin.c_str(), "serve", "--config", config.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    for (int i = 0; i < 1000 && port_ == 0; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      const std::string text = test_support::slurp(out);
      const auto at = text.find("http://127.0.0.1:");
      if (at != std::string::npos && text.find(' ', at) != std::string::npos) port_ = std::stoi(text.substr(at + 17));
    }
  }
  ~ServeProcess() { stop(SIGTERM); }
  void stop(int signal) {
    if (pid_ <= 0) return;
    ::kill(pid_, signal);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }
  int port() const { return port_; }

 private:
  pid_t pid_ = -1;
  int port_ = 0;
};

json get(int port, const std::string& path) { return json::parse(http_request(port, "GET", path, kToken).body); }

// Waits until `done` holds for the JSON at `path` (polled every 50 ms, at most `seconds`).
template <class Done>
json wait_for(int port, const std::string& path, Done done, double seconds = 60) {
  json j;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  do {
    j = get(port, path);
    if (done(j)) return j;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  } while (std::chrono::steady_clock::now() < until);
  return j;
}

// Queues `program` for each machine in turn; the job ids in that order (none when one is refused).
std::vector<std::int64_t> submit_each(int port, const std::vector<std::string>& machines, const std::string& program) {
  std::vector<std::int64_t> ids;
  for (const std::string& m : machines) {
    const auto r = http_request(port, "POST", "/api/machines/" + m + "/jobs", kToken, program);
    EXPECT_EQ(r.status, 201) << m << ": " << r.body;
    if (r.status != 201) return {};
    ids.push_back(json::parse(r.body)["id"]);
  }
  return ids;
}

// A shop of `machines` machines m1, m2, ... on ptys at 19200 baud.
struct Shop {
  test_support::TempDir dir;
  std::string config, program_text;
  std::vector<std::string> names;
  int baud;
  explicit Shop(int machines = 2, int line_baud = 19200) : baud(line_baud) {
    const auto token = dir.write("shop.token", kToken + "\n");
    ::chmod(token.c_str(), 0600);
    std::string text = "[service]\nlisten = \"127.0.0.1:0\"\ntoken_file = \"shop.token\"\ndata_dir = \"var\"\n";
    for (int m = 1; m <= machines; ++m) {
      std::string name(1, 'm');
      name.append(std::to_string(m));
      names.push_back(name);
      text += "[[machine]]\nname = \"" + names.back() + "\"\nport = \"" + tty(names.back()) +
              "\"\nbaud = " + std::to_string(baud) + "\n";
    }
    config = dir.write("shop.toml", text).string();
    program_text = dnc_test::finishing_program(500, 20);  // ~11 KB: about 6 s at 19200
  }
  std::string tty(const std::string& m) const { return (dir.path() / (m + ".tty")).string(); }
  std::vector<std::string> sim_args(const std::string& m, const std::string& trace) const {
    return {"--link", tty(m), "--baud", std::to_string(baud), "--speed", "20", "--trace", trace};
  }
};

TEST(Serve, KilledWhileStreamingTheJobsAreInterruptedAndResumeToTheEnd) {
  Shop shop(4);
  std::vector<std::int64_t> ids;
  std::map<std::string, std::size_t> executing;  // the service's estimate of each control's block, at the kill
  const auto trace = [&](const std::string& m, const char* run) { return (shop.dir.path() / (m + run)).string(); };
  {
    std::vector<std::unique_ptr<test_support::SimProcess>> sims;
    for (const auto& m : shop.names)
      sims.push_back(std::make_unique<test_support::SimProcess>(shop.sim_args(m, trace(m, "a.csv"))));
    ServeProcess serve(shop.config, (shop.dir.path() / "serve1.out").string());
    ASSERT_GT(serve.port(), 0);
    ids = submit_each(serve.port(), shop.names, shop.program_text);
    ASSERT_EQ(ids.size(), shop.names.size());
    for (const std::int64_t id : ids) {
      const json j = wait_for(serve.port(), "/api/jobs/" + std::to_string(id),
                              [](const json& j) { return j["bytes_sent"].get<int>() > 3000; });
      ASSERT_EQ(j["state"], "streaming") << j.dump();
    }
    for (const json& m : get(serve.port(), "/api/machines")) {
      ASSERT_TRUE(m["executing_line"].is_number()) << m.dump();
      executing[m["name"]] = m["executing_line"].get<std::size_t>();
    }
    serve.stop(SIGKILL);
  }  // the simulators go with their line
  // Started again: every job interrupted, each with a restart point; nothing runs until a person asks.
  std::vector<std::unique_ptr<test_support::SimProcess>> sims;
  for (const auto& m : shop.names)
    sims.push_back(std::make_unique<test_support::SimProcess>(shop.sim_args(m, trace(m, "b.csv"))));
  ServeProcess serve(shop.config, (shop.dir.path() / "serve2.out").string());
  ASSERT_GT(serve.port(), 0);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const json j = get(serve.port(), "/api/jobs/" + std::to_string(ids[k]));
    EXPECT_EQ(j["state"], "interrupted") << j.dump();
    EXPECT_EQ(j["interruptions"], 1);
    ASSERT_TRUE(j["restart_line"].is_number()) << j.dump();
    // No block skipped: the restart is at or before the first line the control had not run.
    std::ifstream first_run(trace(shop.names[k], "a.csv"));
    std::size_t last_run = 0;
    for (std::string row; std::getline(first_run, row);)
      last_run = std::max<std::size_t>(last_run, std::atol(row.c_str()));
    EXPECT_LE(j["restart_line"].get<std::size_t>(), last_run + 1) << shop.names[k];
    // The block the view marks is one the control had reached: never ahead of it.
    EXPECT_GT(executing[shop.names[k]], 0u);
    EXPECT_LE(executing[shop.names[k]], last_run + 1) << shop.names[k];
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(get(serve.port(), "/api/jobs/" + std::to_string(ids[0]))["state"], "interrupted");
  for (const std::int64_t id : ids) {
    EXPECT_EQ(http_request(serve.port(), "POST", "/api/jobs/" + std::to_string(id) + "/resume", kToken).status, 200);
  }
  for (const std::int64_t id : ids) {
    const json j = wait_for(serve.port(), "/api/jobs/" + std::to_string(id),
                            [](const json& j) { return j["state"] == "completed" || j["state"] == "failed"; });
    EXPECT_EQ(j["state"], "completed") << j.dump();
  }
  // The resumed sends began with the retract to the safe height, at rapid.
  for (const auto& m : shop.names) {
    std::ifstream in(trace(m, "b.csv"));
    std::string header, first;
    std::getline(in, header);
    std::getline(in, first);
    double z = 0, feed = -1;
    std::size_t block = 0;
    double x = 0, y = 0;
    ASSERT_EQ(std::sscanf(first.c_str(), "%zu,%lf,%lf,%lf,%lf", &block, &x, &y, &z, &feed), 5) << first;
    EXPECT_DOUBLE_EQ(z, 10.0) << m;
    EXPECT_EQ(feed, 0.0) << m;
  }
  serve.stop(SIGTERM);
  service::JobStore store(shop.dir.path() / "var" / "jobs.db");
  EXPECT_EQ(store.integrity_check(), "ok");
}

TEST(Serve, AMachineWhoseControlVanishesGoesOfflineAlone) {
  Shop shop;
  test_support::SimProcess sim1(shop.sim_args("m1", (shop.dir.path() / "a1.csv").string()));
  auto sim2 = std::make_unique<test_support::SimProcess>(shop.sim_args("m2", (shop.dir.path() / "a2.csv").string()));
  ServeProcess serve(shop.config, (shop.dir.path() / "serve.out").string());
  ASSERT_GT(serve.port(), 0);
  const std::vector<std::int64_t> ids = submit_each(serve.port(), shop.names, shop.program_text);
  ASSERT_EQ(ids.size(), 2u);
  wait_for(serve.port(), "/api/jobs/" + std::to_string(ids[1]),
           [](const json& j) { return j["bytes_sent"].get<int>() > 2000; });
  sim2->send_signal(SIGKILL);  // the cable pulled: its pty goes with it
  const json m2 = wait_for(serve.port(), "/api/jobs/" + std::to_string(ids[1]),
                           [](const json& j) { return j["state"] != "streaming" && j["state"] != "held"; });
  EXPECT_EQ(m2["state"], "interrupted") << m2.dump();
  const json m1 = wait_for(serve.port(), "/api/jobs/" + std::to_string(ids[0]),
                           [](const json& j) { return j["state"] == "completed" || j["state"] == "interrupted"; });
  EXPECT_EQ(m1["state"], "completed") << m1.dump();
  const json machines = get(serve.port(), "/api/machines");
  EXPECT_EQ(machines[0]["state"], "idle");
  EXPECT_EQ(machines[1]["state"], "offline");
}

// A control that holds the line past the port profile's abort limit (an alarm, a feed hold nobody released)
// puts its machine in `alarm`, the job interrupted with its restart point; the other machine streams on.
TEST(Serve, AControlHoldingTheLinePastTheLimitPutsItsMachineInAlarm) {
  Shop shop;
  std::string port_profile = test_support::slurp(std::string(SPIRALDNC_SOURCE_DIR) + "/config/ports/802d-default.toml");
  port_profile = std::regex_replace(port_profile, std::regex("\nxoff_abort_s = [0-9.]+"), "\nxoff_abort_s = 1.0");
  port_profile = std::regex_replace(port_profile, std::regex("\nxoff_timeout_action = \"wait\""),
                                    "\nxoff_timeout_action = \"abort\"");
  const auto abort_profile = shop.dir.write("abort.toml", port_profile);
  std::string config = test_support::slurp(shop.config);
  const std::string m2 = "name = \"m2\"\n";
  config.insert(config.find(m2) + m2.size(), "port_profile = \"" + abort_profile.string() + "\"\n");
  shop.dir.write("shop.toml", config);
  test_support::SimProcess sim1(shop.sim_args("m1", (shop.dir.path() / "a1.csv").string()));
  auto args2 = shop.sim_args("m2", (shop.dir.path() / "a2.csv").string());
  args2.insert(args2.end(), {"--fault", "hold-xoff-ms=6000@block=60"});
  test_support::SimProcess sim2(args2);
  ServeProcess serve(shop.config, (shop.dir.path() / "serve.out").string());
  ASSERT_GT(serve.port(), 0);
  const std::vector<std::int64_t> ids = submit_each(serve.port(), shop.names, shop.program_text);
  ASSERT_EQ(ids.size(), 2u);
  const json holding = wait_for(serve.port(), "/api/jobs/" + std::to_string(ids[1]),
                                [](const json& j) { return j["state"] == "held" || j["state"] == "interrupted"; });
  EXPECT_EQ(holding["state"], "held") << "while its control holds the line: " << holding.dump();
  const json held = wait_for(serve.port(), "/api/jobs/" + std::to_string(ids[1]), [](const json& j) {
    return j["state"] != "queued" && j["state"] != "streaming" && j["state"] != "held";
  });
  EXPECT_EQ(held["state"], "interrupted") << held.dump();
  EXPECT_TRUE(held["restart_line"].is_number()) << held.dump();
  EXPECT_NE(held["reason"].get<std::string>().find("XOFF"), std::string::npos) << held.dump();
  json machines = get(serve.port(), "/api/machines");
  EXPECT_EQ(machines[1]["state"], "alarm") << machines.dump();
  const json m1 = wait_for(serve.port(), "/api/jobs/" + std::to_string(ids[0]),
                           [](const json& j) { return j["state"] == "completed" || j["state"] == "interrupted"; });
  EXPECT_EQ(m1["state"], "completed") << m1.dump();
  machines = get(serve.port(), "/api/machines");
  EXPECT_EQ(machines[0]["state"], "idle");
  EXPECT_EQ(machines[1]["state"], "alarm") << "it waits for a person";
}

// A loop thread count out of range is refused on one line, exit 2, before anything starts.
TEST(Serve, AThreadCountOutOfRangeIsAUsageError) {
  Shop shop;
  const auto r =
      test_support::run_command(test_support::spiraldnc_binary() + " serve --config " + shop.config + " --threads 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--threads"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

// A mesh uploaded with ?plan is planned as `plan` plans it (the options by name) and its program queued; bad
// options are 422 naming them. The machine has no control connected: the job then waits, interrupted.
TEST(Serve, AMeshUploadIsPlannedAndQueued) {
  Shop shop;
  ServeProcess serve(shop.config, (shop.dir.path() / "serve.out").string());
  ASSERT_GT(serve.port(), 0);
  std::ifstream in(std::string(SPIRALDNC_SOURCE_DIR) + "/data/sample-part.stl", std::ios::binary);
  const std::string mesh((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto planned = http_request(serve.port(), "POST", "/api/machines/m1/jobs?plan&scallop=0.05", kToken, mesh);
  ASSERT_EQ(planned.status, 201) << planned.body;
  const std::string id = std::to_string(json::parse(planned.body)["id"].get<std::int64_t>());
  const auto program = http_request(serve.port(), "GET", "/api/jobs/" + id + "/program", kToken);
  EXPECT_EQ(program.body.rfind("%_N_", 0), 0u) << program.body.substr(0, 80);
  EXPECT_NE(program.body.find("M30"), std::string::npos);
  const auto bad = http_request(serve.port(), "POST", "/api/machines/m1/jobs?plan&scallop=big", kToken, mesh);
  EXPECT_EQ(bad.status, 422);
  EXPECT_NE(bad.body.find("scallop=big: not a number"), std::string::npos) << bad.body;
  const auto unknown =
      http_request(serve.port(), "POST", "/api/machines/m1/jobs?plan&scallop=0.05&speed=2", kToken, mesh);
  EXPECT_EQ(unknown.status, 422);
  EXPECT_NE(unknown.body.find("'speed'"), std::string::npos) << unknown.body;
  EXPECT_EQ(http_request(serve.port(), "POST", "/api/machines/m1/jobs?plan&scallop=0.05", kToken, "solid x\n").status,
            422);
  EXPECT_EQ(http_request(serve.port(), "GET", "/api/jobs?plan", kToken).status, 400);
}

// A mesh uploaded with ?plan&dryrun is planned, run against a simulated control at the machine's line rate and
// verified against the mesh before it is queued: the job carries the dry run's verdict and its error map, which
// the browser view shows beside the tool path.
TEST(Serve, AMeshUploadWithADryRunCarriesItsVerdictAndErrorMap) {
  Shop shop(1, 115200);
  ServeProcess serve(shop.config, (shop.dir.path() / "serve.out").string());
  ASSERT_GT(serve.port(), 0);
  std::ifstream in(std::string(SPIRALDNC_SOURCE_DIR) + "/data/sample-part.stl", std::ios::binary);
  const std::string mesh((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto plain = http_request(serve.port(), "POST", "/api/machines/m1/jobs?plan&scallop=0.2", kToken, mesh);
  ASSERT_EQ(plain.status, 201) << plain.body;
  const std::string plain_id = std::to_string(json::parse(plain.body)["id"].get<std::int64_t>());
  const auto checked =
      http_request(serve.port(), "POST", "/api/machines/m1/jobs?plan&scallop=0.2&dryrun", kToken, mesh);
  ASSERT_EQ(checked.status, 201) << checked.body;
  const std::string id = std::to_string(json::parse(checked.body)["id"].get<std::int64_t>());
  const json job = get(serve.port(), "/api/jobs/" + id);
  ASSERT_TRUE(job["dryrun"].is_string()) << job.dump();
  EXPECT_EQ(job["dryrun"].get<std::string>().rfind("dry run passed", 0), 0u) << job.dump();
  EXPECT_TRUE(job["errormap"].get<bool>());
  const auto png = http_request(serve.port(), "GET", "/api/jobs/" + id + "/errormap", kToken);
  ASSERT_EQ(png.status, 200);
  EXPECT_EQ(png.body.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  // The program queued is the one the dry run ran, byte for byte.
  const auto program = http_request(serve.port(), "GET", "/api/jobs/" + id + "/program", kToken);
  std::ifstream ran(shop.dir.path() / "var" / "programs" / ("J" + id + ".mpf.dryrun") / "program.mpf",
                    std::ios::binary);
  EXPECT_EQ(program.body, std::string((std::istreambuf_iterator<char>(ran)), std::istreambuf_iterator<char>()));
  const json plain_job = get(serve.port(), "/api/jobs/" + plain_id);
  EXPECT_TRUE(plain_job["dryrun"].is_null());
  EXPECT_EQ(http_request(serve.port(), "GET", "/api/jobs/" + plain_id + "/errormap", kToken).status, 404);
  // In the browser: the newest job (this one) picked, its error map drawn below the tool path.
  const std::string script = std::string(SPIRALDNC_SOURCE_DIR) + "/tests/support/browser_check.py";
  const auto r = test_support::run_command("/usr/bin/python3 " + script +
                                           " http://127.0.0.1:" + std::to_string(serve.port()) + " " + kToken + " 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json seen = json::parse(r.out);
  EXPECT_GT(seen["errormap_width"].get<int>(), 100) << seen.dump();
  EXPECT_EQ(seen["dryrun"].get<std::string>(), job["dryrun"].get<std::string>());
}

// The browser view in a real headless Chromium (tests/support/browser_check.py): a card per machine with its
// state and progress bar, the job table, and the newest job's tool path drawn on the 3D canvas; the token
// taken from the address does not stay in it.
TEST(Serve, TheBrowserViewShowsTheMachinesTheirJobsAndAToolPath) {
  Shop shop;
  test_support::SimProcess sim1(shop.sim_args("m1", (shop.dir.path() / "a1.csv").string()));
  test_support::SimProcess sim2(shop.sim_args("m2", (shop.dir.path() / "a2.csv").string()));
  ServeProcess serve(shop.config, (shop.dir.path() / "serve.out").string());
  ASSERT_GT(serve.port(), 0);
  ASSERT_EQ(submit_each(serve.port(), shop.names, shop.program_text).size(), 2u);
  const std::string script = std::string(SPIRALDNC_SOURCE_DIR) + "/tests/support/browser_check.py";
  const auto r = test_support::run_command("/usr/bin/python3 " + script +
                                           " http://127.0.0.1:" + std::to_string(serve.port()) + " " + kToken + " 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json seen = json::parse(r.out);
  ASSERT_EQ(seen["cards"].size(), 2u) << seen.dump();
  EXPECT_EQ(seen["cards"][0]["name"], "m1");
  EXPECT_EQ(seen["cards"][1]["name"], "m2");
  for (const auto& card : seen["cards"]) {
    const std::string state = card["state"];
    EXPECT_TRUE(state.rfind("streaming", 0) == 0 || state.rfind("held", 0) == 0 || state == "idle") << state;
    EXPECT_NE(card["bar"].get<std::string>().find('%'), std::string::npos);
  }
  EXPECT_EQ(seen["jobs"].size(), 2u);
  EXPECT_GT(seen["path_pixels"].get<int>(), 100) << "the tool path is drawn";
  ASSERT_TRUE(seen["marker_line"].is_number()) << seen.dump();
  EXPECT_GT(seen["marker_line"].get<int>(), 0) << "the block being executed (or the end) is marked";
  EXPECT_FALSE(seen["address_has_token"].get<bool>());
  // The page itself needs no token; its data does.
  EXPECT_EQ(http_request(serve.port(), "GET", "/").status, 200);
  EXPECT_EQ(http_request(serve.port(), "GET", "/three.min.js").status, 200);
  EXPECT_EQ(http_request(serve.port(), "GET", "/api/jobs").status, 401);
}

}  // namespace
