// `spiraldnc serve --config FILE [--listen HOST:PORT] [--threads N]`: the shop's DNC service (service::ShopService and
// its HTTP API) until SIGINT or SIGTERM. Jobs streaming then stop at a block boundary and are `interrupted`.
#include <signal.h>

#include <nlohmann/json.hpp>

#include <iostream>
#include <map>

#include "app/commands/command_table.h"
#include "app/jobs/dryrun_job.h"
#include "app/jobs/plan_job.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "service/http_api.h"
#include "service/shop_config.h"
#include "service/shop_service.h"

namespace app {
namespace {

double plan_number(const std::string& key, const std::string& value) {
  try {
    std::size_t used = 0;
    const double v = std::stod(value, &used);
    if (used == value.size()) return v;
  } catch (const std::exception&) {
  }
  throw common::InputError("plan option " + key + "=" + value + ": not a number");
}

// ?plan&dryrun: the planned program runs against a simulated control at the machine's line rate and is verified
// against the mesh first, as `spiraldnc dryrun` does; only a program that would not scrap the part is queued.
service::DryRunRecord dry_run_upload(const PlanJobArgs& plan, const std::filesystem::path& program) {
  DryrunArgs d;
  d.plan = plan;
  d.baud = plan.baud;
  std::filesystem::path dir = program;
  dir += ".dryrun";
  d.out_dir = dir.string();
  const int verdict = run_dryrun(d);
  const auto report = nlohmann::json::parse(common::read_file(dir / "dryrun.json"));
  std::string summary = report.value("passed", false) ? "dry run passed" : "dry run failed";
  std::string sep = ": ";
  for (const auto& check : report["checks"]) {
    if (check.value("ok", true)) continue;
    summary.append(sep).append(check.value("check", "?")).append(" (").append(check.value("detail", "")).append(")");
    sep = "; ";
  }
  if (verdict != common::kExitOk) throw common::InputError(summary + "; not queued");
  common::write_file_atomically(program, common::read_file(dir / "program.mpf"));
  return {summary, dir / "errormap.png"};
}

// ?plan uploads: `plan`'s options by name (without the dashes), through the same planning job as `plan`.
service::DryRunRecord plan_upload(const std::filesystem::path& mesh, const service::MachineEntry& machine,
                                  const std::map<std::string, std::string>& options,
                                  const std::filesystem::path& program) {
  PlanJobArgs a;
  a.mesh = mesh.string();
  a.output = program.string();
  a.profile = machine.profile.string();
  a.port = machine.port_profile.string();
  if (machine.baud > 0) a.baud = machine.baud;
  if (!options.count("scallop")) throw common::InputError("plan option scallop=H is required (the scallop height, mm)");
  for (const auto& [key, value] : options) {
    if (key == "scallop")
      a.scallop_mm = plan_number(key, value);
    else if (key == "radius")
      a.radius_mm = plan_number(key, value);
    else if (key == "feed")
      a.feed_mm_per_min = plan_number(key, value);
    else if (key == "spindle")
      a.spindle_rpm = plan_number(key, value);
    else if (key == "safe_z")
      a.safe_z_mm = plan_number(key, value);
    else if (key == "stock")
      a.stock_mm = plan_number(key, value);
    else if (key == "strategy")
      a.strategy = value;
    else if (key == "mode")
      a.mode = value;
    else if (key == "curvature")
      a.curvature = value;
    else if (key == "dryrun")
      continue;
    else
      throw common::InputError("plan option '" + key +
                               "': not one of scallop, radius, feed, spindle, safe_z, "
                               "stock, strategy, mode, curvature, dryrun");
  }
  if (a.strategy != "spiral" && a.strategy != "vertex-spiral" && a.strategy != "parallel" && a.strategy != "contour")
    throw common::InputError("plan option strategy=" + a.strategy + ": spiral, vertex-spiral, parallel or contour");
  if (options.count("dryrun")) return dry_run_upload(a, program);
  run_plan_job(a);
  return {};
}

struct ServeOptions {
  std::string config;
  std::string listen;
  unsigned threads = 0;
};

int run(const ServeOptions& o) {
  service::ShopConfig config = service::load_shop_config(o.config);
  if (!o.listen.empty())
    service::parse_listen(o.listen, "--listen", config.service.listen_host, config.service.listen_port);
  const std::string token = service::read_token(config.service.token_file);
  // The signals are taken by sigwait below, not by the default action, in every thread started from here.
  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGINT);
  sigaddset(&stop, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop, nullptr);
  service::ShopService shop(config, o.threads);
  shop.set_planner(plan_upload);
  service::HttpApi api(shop, token);
  std::cout << "listening on http://" << config.service.listen_host << ":" << api.port() << " ("
            << config.machines.size() << " machines on " << shop.loop().threads() << " loop threads, data in "
            << config.service.data_dir.string() << ")" << std::endl;
  int received = 0;
  sigwait(&stop, &received);
  std::cerr << "serve: " << (received == SIGINT ? "SIGINT" : "SIGTERM")
            << ": stopping; streaming jobs stop at a block boundary\n";
  return 0;
}

}  // namespace

void add_serve_command(CLI::App& root, CommandTable& table) {
  auto o = std::make_shared<ServeOptions>();
  CLI::App* sub = root.add_subcommand("serve", "Run the shop's DNC service: every machine, a job queue, an HTTP API");
  sub->add_option("--config", o->config, "Shop configuration (config/shop.toml is the example)")->required();
  sub->add_option("--listen", o->listen, "HOST:PORT to listen on instead of the config's (PORT 0: any free one)");
  sub->add_option("--threads", o->threads,
                  "Threads of the event loop (default: one per 16 machines, at most one per core)")
      ->check(CLI::Range(1u, 256u));
  table.push_back({sub, [o]() { return run(*o); }});
}

}  // namespace app
