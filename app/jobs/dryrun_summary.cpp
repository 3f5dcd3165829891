#include "app/jobs/dryrun_summary.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "app/jobs/verify_report.h"
#include "common/atomic_file.h"

namespace app {
namespace {

using nlohmann::json;

std::string fmt_number(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// A share in %, two decimals; a few cells of a million print as "under 0.01", not as "0.00".
std::string share_pct(double pct) { return pct > 0 && pct < 0.005 ? "under 0.01" : fmt_number(pct, 2); }

// " at X.. Y.." for a worst cell, nothing when there is none.
std::string at_xy(double x_mm, double y_mm) {
  return std::isnan(x_mm) ? "" : " at X" + fmt_number(x_mm, 2) + " Y" + fmt_number(y_mm, 2);
}

// A failed critical check would scrap the part or stop the machine (exit 1); the others leave material that a
// re-cut removes, and are warnings.
struct Check {
  std::string name;
  bool ok;
  std::string detail;
  bool critical = true;
};

std::vector<Check> verdict(const PlanJobResult& plan, const StreamTotals& t, const engine::VerifyResult& v,
                           double speed) {
  const auto& s = v.stats;
  // The planner keeps every segment within the gouge tolerance; the program's words then round X, Y and Z by
  // half a unit of the last decimal each, which on slopes up to 45 degrees adds up to about one unit in Z.
  const double rounding_mm = std::pow(10.0, -plan.machine.decimals);
  const double gouge_limit_mm = s.gouge_tolerance_mm + rounding_mm;
  std::vector<Check> checks = {
      {"no gouge", s.max_overcut_mm <= gouge_limit_mm,
       "max over-cut " + fmt_number(s.max_overcut_mm, 4) + " mm" + at_xy(s.max_overcut_x_mm, s.max_overcut_y_mm) +
           " (tolerance " + fmt_number(s.gouge_tolerance_mm, 4) + " + rounding " + fmt_number(rounding_mm, 4) + ")"},
      {"no rapid through material", s.rapid_cut_cells == 0, std::to_string(s.rapid_cut_cells) + " cells"},
      // Judged along the design's normal, the direction the scallop height (the allowance) is defined in: on a
      // flank of slope a a scallop of h stands h / cos a above the design along Z.
      {"under-cut within allowance",
       s.max_undercut_normal_mm <= s.allowance_mm + v.machined.grid().cell_mm * 0.01 + 1e-6,
       "max under-cut " + fmt_number(s.max_undercut_normal_mm, 4) + " mm along the normal" +
           at_xy(s.max_undercut_normal_x_mm, s.max_undercut_normal_y_mm) + " (" + fmt_number(s.max_undercut_mm, 4) +
           " along Z; allowance " + fmt_number(s.allowance_mm, 4) + "), " +
           share_pct(100 - s.within_allowance_normal_pct) + " % of the part beyond it",
       false},
      {"coverage complete", s.coverage_pct >= 99.9, fmt_number(s.coverage_pct, 2) + " % of the part reached", false},
      {"no buffer overflow", t.overflows == 0, std::to_string(t.overflows) + " overflows"},
      {"program complete", plan.summary.cl_points > 0, std::to_string(plan.summary.cl_points) + " CL points"},
  };
  // In real time, one uninterrupted send, the simulator's axes should take what the estimate says.
  if (speed <= 1 && t.sends == 1 && plan.summary.estimated_time_s > 0) {
    const double est = plan.summary.estimated_time_s, sim = t.simulated_machining_s;
    checks.push_back({"machining time as estimated", std::fabs(sim - est) <= 0.1 * est,
                      "simulator " + fmt_number(sim, 1) + " s, estimate " + fmt_number(est, 1) + " s (" +
                          fmt_number(100 * (sim - est) / est, 1) + " %, within 10 %)",
                      false});
  }
  return checks;
}

}  // namespace

StreamTotals stream_totals(const std::vector<SendRecord>& sends, const common::PortProfile& port) {
  StreamTotals t;
  double unheld_s = 0;
  for (const auto& r : sends) {
    ++t.sends;
    if (r.outcome.status != dnc::StreamStatus::Completed)
      t.interruptions.push_back(
          {t.sends, dnc::to_string(r.outcome.status), r.outcome.reason, r.outcome.last_line_written});
    t.seconds += r.outcome.seconds;
    t.held_s += r.outcome.held_s;
    unheld_s += std::max(0.0, r.outcome.seconds - r.outcome.held_s);
    t.wire_bytes += r.outcome.wire_bytes;
    t.xoff_holds += r.outcome.xoff_count;
    const json& st = r.state;
    t.bytes_after_xoff_max = std::max<std::size_t>(t.bytes_after_xoff_max, st.value("bytes_after_xoff_max", 0));
    t.overflows += st.value("overflows", std::size_t{0});
    t.simulated_machining_s += st.value("machining_s", 0.0);
    if (st.contains("starvation")) {
      t.starvations += st["starvation"].value("count", std::size_t{0});
      t.starvation_dwell_s += st["starvation"].value("total_dwell_s", 0.0);
    }
    if (st.contains("alarms"))
      for (const auto& alarm : st["alarms"]) t.alarms.push_back(alarm.dump());
  }
  if (unheld_s > 0) t.line_efficiency = static_cast<double>(t.wire_bytes) / (port.line_bytes_per_s() * unheld_s);
  return t;
}

dnc::MachineStarvation machine_starvation(const std::filesystem::path& program, const common::MachineProfile& machine,
                                          const common::PortProfile& port) {
  const std::size_t line_end = port.line_ending == common::LineEnding::CrLf ? 2 : 1;
  return dnc::machine_time_starvation(dnc::timed_blocks(common::read_file(program), machine, line_end),
                                      port.line_bytes_per_s(), machine.buffer_size_bytes);
}

int print_dryrun_summary(const std::filesystem::path& out_dir, const std::string& mesh, const PlanJobResult& plan,
                         const common::PortProfile& port, const StreamTotals& t, const engine::VerifyResult& v,
                         double speed) {
  const auto& p = plan.summary;
  const auto& s = v.stats;
  const auto checks = verdict(plan, t, v, speed);
  bool ok = true, warnings = false;
  for (const auto& c : checks) {
    if (c.critical) ok = ok && c.ok;
    warnings = warnings || !c.ok;
  }

  std::ostringstream out;
  out << "dry run: " << mesh << "\n"
      << "  mesh            " << p.triangles_in << " triangles\n"
      << "  plan            " << p.strategy << " " << p.mode << ", r " << plan.radius_mm << " mm, scallop "
      << p.scallop_mm << " mm: " << p.cl_points << " CL points, " << p.rows << " rows\n"
      << "  path            " << fmt_number(p.feed_length_mm, 1) << " mm cutting, " << fmt_number(p.rapid_length_mm, 1)
      << " mm rapid, " << p.retracts << " retractions, " << fmt_number(p.machining_time_s, 1)
      << " s at the programmed feed\n"
      << "  machining time  " << fmt_number(p.estimated_time_s, 1) << " s estimated with the axes' accelerations; "
      << fmt_number(t.machine.machining_s, 1) << " s in the machine's time at " << port.baud
      << " baud (waits for data included); the simulator ran it in " << fmt_number(t.simulated_machining_s, 1) << " s"
      << (speed > 1 ? " of its time, where the line is " + fmt_number(speed, 0) + "x slower" : std::string()) << "\n"
      << "  program         " << p.program_blocks << " blocks, " << p.program_bytes << " bytes; planned in "
      << fmt_number(p.seconds, 2) << " s\n"
      << "  streaming       " << t.sends << (t.sends == 1 ? " send, " : " sends (resumed), ")
      << fmt_number(t.seconds, 1) << " s at " << port.baud << " baud, line efficiency "
      << fmt_number(100 * t.line_efficiency, 1) << " %\n"
      << "  flow control    " << t.xoff_holds << " XOFF holds (" << fmt_number(t.held_s, 1) << " s), at most "
      << t.bytes_after_xoff_max << " bytes after XOFF, " << t.overflows << " overflows\n"
      << "  starvation      " << t.machine.events << " events, " << fmt_number(t.machine.total_s, 2)
      << " s in the machine's time at " << port.baud << " baud"
      << (t.machine.events ? " from block " + std::to_string(t.machine.first_block) +
                                 ": the axes would wait for data (witness marks): raise the baud or the merge tolerance"
                           : "")
      << (speed > 1 ? "; the simulator, " + fmt_number(speed, 0) + "x faster than real time (its line " +
                          fmt_number(speed, 0) + "x slower for the axes), saw " + std::to_string(t.starvations)
                    : "")
      << "\n"
      << (plan.line_rate_warning.empty() ? "" : "  line rate       " + plan.line_rate_warning + "\n")
      << "  verification    max under-cut " << fmt_number(s.max_undercut_mm, 4) << " mm ("
      << fmt_number(s.max_undercut_normal_mm, 4) << " along the normal), max over-cut "
      << fmt_number(s.max_overcut_mm, 4) << " mm, allowance " << fmt_number(s.allowance_mm, 4) << " mm, "
      << fmt_number(s.within_allowance_pct, 2) << " % within, coverage " << fmt_number(s.coverage_pct, 2) << " %\n";
  for (const auto& i : t.interruptions)
    out << "  interrupted     send " << i.send << " after line " << i.last_line_written << ": " << i.reason
        << "; resumed from the journal\n";
  for (const auto& alarm : t.alarms) out << "  alarm           " << alarm << "\n";
  for (const auto& c : checks)
    out << "  " << (c.ok ? "ok   " : c.critical ? "FAIL " : "WARN ") << c.name << ": " << c.detail << "\n";
  out << "  files           " << (out_dir / "program.mpf").string() << ", " << (out_dir / "trace.csv").string() << ", "
      << (out_dir / "verify.json").string() << ", " << (out_dir / "errormap.png").string() << ", "
      << (out_dir / "dryrun.json").string() << "\n"
      << (!ok        ? "dry run FAILED: the part would be scrapped or the job stopped (see FAIL above)\n"
          : warnings ? "dry run passed with warnings: no gouge, but material is left where WARN says\n"
                     : "dry run passed: the part verifies\n");
  std::cout << out.str();

  json checks_json = json::array();
  for (const auto& c : checks)
    checks_json.push_back({{"check", c.name}, {"ok", c.ok}, {"critical", c.critical}, {"detail", c.detail}});
  json interruptions = json::array();
  for (const auto& i : t.interruptions)
    interruptions.push_back(
        {{"send", i.send}, {"status", i.status}, {"reason", i.reason}, {"last_line_written", i.last_line_written}});
  const json verify = verify_stats_json(v);
  const json report = {{"mesh", mesh},
                       {"passed", ok},
                       {"checks", checks_json},
                       {"plan", json::parse(engine::plan_summary_json(p))},
                       {"stream",
                        {{"sends", t.sends},
                         {"seconds", t.seconds},
                         {"baud", port.baud},
                         {"wire_bytes", t.wire_bytes},
                         {"line_efficiency", t.line_efficiency},
                         {"xoff_holds", t.xoff_holds},
                         {"held_s", t.held_s},
                         {"bytes_after_xoff_max", t.bytes_after_xoff_max},
                         {"overflows", t.overflows},
                         {"starvations", t.machine.events},
                         {"starvation_dwell_s", t.machine.total_s},
                         {"machining_s", t.machine.machining_s},
                         {"simulated_starvations", t.starvations},
                         {"simulated_starvation_dwell_s", t.starvation_dwell_s},
                         {"alarms", t.alarms},
                         {"interruptions", interruptions},
                         {"line_rate_warning", plan.line_rate_warning}}},
                       {"verify", verify}};
  common::write_file_atomically(out_dir / "verify.json", verify.dump(2) + "\n");
  common::write_file_atomically(out_dir / "dryrun.json", report.dump(2) + "\n");
  return ok ? 0 : 1;
}

}  // namespace app
