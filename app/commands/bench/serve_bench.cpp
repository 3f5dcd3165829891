// `spiraldnc bench serve --machines N --baud B`: N simulated controls (each its own process on a pty, a 4 KB
// reload buffer and execution slower than the line, so XOFF holds come), one service streaming to all of
// them at once; one JSON line:
//   {"machines":16,"baud":38400,"completed":16,"min_line_fraction":0.99,"max_bytes_after_xoff":24,
//    "service_cpu_of_one_core":0.08,...}
// line_fraction is each send's bytes per second while not held over the line rate, as `stream` reports it.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <thread>

#include "app/commands/bench/bench_report.h"
#include "app/commands/bench/bench_table.h"
#include "common/child_process.h"
#include "common/atomic_file.h"
#include "common/profile_text.h"
#include "common/error.h"
#include "common/port_profile.h"
#include "common/profile_locator.h"
#include "service/shop_service.h"

namespace app {
namespace {

namespace fs = std::filesystem;

struct BenchOptions {
  int machines = 16;
  int baud = 38400;
  std::size_t bytes = 24000;
  double speed = 6;
  unsigned threads = 0;  // the service's loop threads; 0: one per 16 machines
};

// The bundled machine profile with a 4 KB reload buffer, so every program fills it several times.
fs::path small_buffer_profile(const fs::path& dir) {
  const std::string text = common::read_file(common::locate_profile(common::ProfileKind::Machine, "siemens-802d"));
  const fs::path out = dir / "machine.toml";
  common::write_file_atomically(out, common::with_toml_value(text, "size_bytes", "4096"));
  return out;
}

int run(const BenchOptions& o) {
  if (o.machines < 1 || o.machines > 256)
    throw common::InputError("--machines " + std::to_string(o.machines) + ": 1..256");
  if (!common::is_standard_baud(o.baud))
    throw common::InputError("--baud " + std::to_string(o.baud) + ": not a standard rate");
  const fs::path dir = fs::temp_directory_path() / ("spiraldnc-bench-serve-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path profile = small_buffer_profile(dir);
  std::vector<std::unique_ptr<common::ChildProcess>> sims;
  std::string machines;
  for (int m = 0; m < o.machines; ++m) {
    const fs::path tty = dir / ("m" + std::to_string(m) + ".tty");
    sims.push_back(std::make_unique<common::ChildProcess>(
        common::ChildProcess::self_binary(),
        std::vector<std::string>{"-q", "sim", "--once", "--link", tty.string(), "--baud", std::to_string(o.baud),
                                 "--speed", std::to_string(o.speed), "--profile", profile.string(), "--report",
                                 (dir / ("m" + std::to_string(m) + ".json")).string()}));
    sims.back()->read_line(10);
    machines += "[[machine]]\nname = \"m" + std::to_string(m) + "\"\nport = \"" + tty.string() +
                "\"\nbaud = " + std::to_string(o.baud) + "\nprofile = \"" + profile.string() + "\"\n";
  }
  common::write_file_atomically(dir / "shop.token", "bench-serve-token-0123456789\n");
  ::chmod((dir / "shop.token").c_str(), 0600);
  common::write_file_atomically(dir / "shop.toml",
                                "[service]\nlisten = \"127.0.0.1:0\"\ntoken_file = \"shop.token\"\n"
                                "data_dir = \"var\"\n" +
                                    machines);
  const std::string program = bench_program_of(o.bytes);
  service::ShopService shop(service::load_shop_config(dir / "shop.toml"), o.threads);
  const BenchClock clock;
  std::vector<std::int64_t> ids;
  for (int m = 0; m < o.machines; ++m) {
    const auto submitted = shop.submit("m" + std::to_string(m), program);
    if (const auto* refused = std::get_if<service::Refusal>(&submitted))
      throw common::RuntimeError("bench serve: " + refused->reason);
    ids.push_back(std::get<std::int64_t>(submitted));
  }
  std::vector<service::JobEntry> done;
  for (;;) {
    done.clear();
    for (const std::int64_t id : ids) {
      const auto j = shop.job(id);
      if (j && j->state != service::JobState::Queued && j->state != service::JobState::Streaming &&
          j->state != service::JobState::Held)
        done.push_back(*j);
    }
    if (done.size() == ids.size()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  const double wall_s = clock.wall_s(), cpu_s = clock.cpu_s();
  std::size_t completed = 0;
  double min_fraction = 1e9, sum_fraction = 0;
  for (const auto& j : done) {
    completed += j.state == service::JobState::Completed ? 1 : 0;
    const double f = j.line_fraction.value_or(0);
    min_fraction = std::min(min_fraction, f);
    sum_fraction += f;
  }
  long after_max = 0, xoff = 0, overflows = 0;
  for (int m = 0; m < o.machines; ++m) {
    sims[m]->wait(30);
    const auto report = nlohmann::json::parse(common::read_file(dir / ("m" + std::to_string(m) + ".json")));
    after_max = std::max(after_max, report["bytes_after_xoff_max"].get<long>());
    xoff += report["xoff_sent"].get<long>();
    overflows += report["overflows"].get<long>();
  }
  const nlohmann::ordered_json j = {{"machines", o.machines},
                                    {"baud", o.baud},
                                    {"loop_threads", shop.loop().threads()},
                                    {"program_bytes", program.size()},
                                    {"completed", completed},
                                    {"min_line_fraction", min_fraction},
                                    {"mean_line_fraction", sum_fraction / static_cast<double>(done.size())},
                                    {"max_bytes_after_xoff", after_max},
                                    {"xoff_total", xoff},
                                    {"overflows", overflows},
                                    {"seconds", wall_s},
                                    {"service_cpu_s", cpu_s},
                                    {"service_cpu_of_one_core", cpu_s / wall_s}};
  print_bench_line(j);
  sims.clear();
  fs::remove_all(dir);
  return completed == done.size() ? common::kExitOk : common::kExitRuntime;
}

}  // namespace

void add_serve_bench(CLI::App& bench, CommandTable& table) {
  register_bench<BenchOptions>(
      bench, table, "serve", "One service streaming to N simulated machines at once",
      [](CLI::App& c, BenchOptions& o) {
        c.add_option("--machines", o.machines, "Simulated machines (default 16)");
        c.add_option("--baud", o.baud, "Line rate of every machine (default 38400)");
        c.add_option("--bytes", o.bytes, "Program size per machine (default 24000)");
        c.add_option("--speed", o.speed, "Each simulator's execution speed (default 6: slower than the line)");
        c.add_option("--threads", o.threads,
                     "Threads of the service's event loop (default: one per 16 machines, at most one per core)");
      },
      run);
}

}  // namespace app
