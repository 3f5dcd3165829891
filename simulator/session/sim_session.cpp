#include "simulator/session/sim_session.h"

#include <sys/ioctl.h>

#include <utility>  // before Asio: Boost 1.74 awaitable.hpp uses std::exchange under C++20
#include <boost/asio.hpp>
#include <chrono>
#include <csignal>
#include <memory>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/log.h"
#include "simulator/controller/wire_pacer.h"
#include "simulator/pty/pty_link.h"
#include "simulator/pty/pty_master.h"
#include "simulator/session/control_server.h"
#include "simulator/wire/tcp_wire_end.h"

namespace simulator {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kActiveTick = std::chrono::milliseconds(1);
constexpr auto kIdleTick = std::chrono::milliseconds(5);
constexpr double kStartXonRepeatS = 0.5;  // start_with_xon: XON again while nothing arrived
constexpr double kQuietAfterEndS = 1.0;   // --once: program done, EOT not seen: leave after this quiet
constexpr std::size_t kChunkBytes = 4096;

// The pty (the default) or, with --listen, a TCP port as a serial device server offers one.
std::unique_ptr<WireEnd> open_wire(const SessionOptions& o) {
  if (o.listen) {
    if (o.link) throw common::InputError("--link names a pty; with --listen the sender connects to the TCP port");
    return std::make_unique<TcpWireEnd>(*o.listen);
  }
  return std::make_unique<PtyMaster>(o.port, o.baud);
}

class Session {
 public:
  Session(const SessionOptions& o, std::ostream& out)
      : options_(o),
        wire_(open_wire(o)),
        master_(io_),
        signals_(io_, SIGINT, SIGTERM),
        timer_(io_),
        pacer_(static_cast<double>(o.baud) / o.port.bits_per_char(),
               std::max(64.0, static_cast<double>(o.baud) / o.port.bits_per_char() * 0.05)) {
    if (wire_->wait_fd() >= 0) master_.assign(wire_->wait_fd());
    if (o.link) link_ = std::make_unique<PtyLink>(*o.link, wire_->address());
    if (o.trace) trace_ = std::make_unique<TraceWriter>(*o.trace);
    if (o.receive_to) program_ = std::make_unique<common::AtomicFileWriter>(*o.receive_to);
    ControllerConfig cc{o.mode, o.machine, o.port, o.faults, o.speed, o.start_tip_mm, o.override_pct};
    controller_ = std::make_unique<Controller>(cc, o.alarms ? AlarmTable::load(*o.alarms) : AlarmTable::load_default(),
                                               trace_.get(), program_.get());
    if (o.control) {
      PanelActions panel;
      panel.answer = [this](bool events) { return to_json_line(snapshot(), events); };
      panel.set_override = [this](double pct) {
        controller_->set_override(pct, sim_now());
        spdlog::info("sim: feed override {:.0f} %", pct);
      };
      panel.cycle_stop = [this] { operator_key("NC stop", [this] { controller_->cycle_stop(sim_now()); }); };
      panel.cycle_start = [this] { operator_key("NC start", [this] { controller_->cycle_start(sim_now()); }); };
      panel.reset = [this] { operator_key("reset", [this] { controller_->operator_reset(sim_now()); }); };
      control_ = std::make_unique<ControlServer>(io_, *o.control, std::move(panel));
    }
    out << "port: " << wire_->address() << std::endl;
    if (link_) out << "link: " << link_->path().string() << std::endl;
  }

  ~Session() {
    if (master_.is_open()) master_.release();  // the wire end owns and closes the descriptor
  }

  SessionResult run() {
    start_ = Clock::now();
    controller_->power_on(0);
    flush_output();
    signals_.async_wait([this](boost::system::error_code ec, int sig) {
      if (ec) return;
      spdlog::info("sim: signal {}: stopping", sig);
      stop();
    });
    schedule(kActiveTick);
    io_.run();
    return finish();
  }

 private:
  // A key on the operator's panel: acts, sends what flow characters it caused, and wakes the tick.
  template <class Action>
  void operator_key(const char* name, Action act) {
    act();
    flush_output();
    spdlog::info("sim: {}", name);
    timer_.cancel();
    schedule(std::chrono::milliseconds(0));
  }

  // The controller's state plus what only the session knows (whether the sender's kernel is holding it).
  HmiState snapshot() const {
    HmiState s = controller_->snapshot(sim_now());
    s.sender_held = controller_->xoff_in_force() && sender_stopped_;
    return s;
  }

  double real_now() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  double sim_now() const { return real_now() * options_.speed; }

  void schedule(Clock::duration delay) {
    if (stopping_) return;
    timer_.expires_after(delay);
    timer_.async_wait([this](boost::system::error_code ec) {
      if (!ec) tick();
    });
  }

  void tick() {
    const double real = real_now();
    const double sim = real * options_.speed;
    pacer_.advance_to(real);
    controller_->tick(sim);
    const bool got = pump_wire(sim);
    controller_->tick(sim);
    flush_output();
    if (controller_->line_dead() && wire_->is_open()) {
      spdlog::info("sim: line closed after {} bytes", controller_->snapshot(sim).bytes_received);
      if (master_.is_open()) master_.release();
      wire_->close();
    }
    if (controller_->power_off() ||
        (options_.once &&
         (controller_->finished() || (controller_->program_done() && real - last_data_real_ > kQuietAfterEndS)))) {
      stop();
      return;
    }
    if (got) last_data_real_ = real;
    if (controller_->state() == ControlState::Idle && real - last_xon_real_ > kStartXonRepeatS) {
      controller_->repeat_start_xon();
      last_xon_real_ = real;
    }
    const bool active = got || real - last_data_real_ < 0.05 || controller_->state() == ControlState::Running;
    if (active || !connected_ || !master_.is_open()) {
      schedule(active ? kActiveTick : kIdleTick);
    } else {
      // Idle with a sender connected: wake at its first byte, or at the idle tick.
      schedule(kIdleTick);
      if (!waiting_read_) {
        waiting_read_ = true;
        master_.async_wait(boost::asio::posix::stream_descriptor::wait_read, [this](boost::system::error_code ec) {
          waiting_read_ = false;
          if (!ec && !stopping_) {
            timer_.cancel();
            schedule(std::chrono::milliseconds(0));
          }
        });
      }
    }
  }

  // Takes what the line may carry now. Returns true when data bytes were taken.
  bool pump_wire(double sim) {
    bool got = false;
    char buf[kChunkBytes];
    while (wire_->is_open()) {
      if (controller_->xoff_in_force() && sender_stopped_) {
        pacer_.reset_credit();  // held in the sender's queue: the line is idle
        break;
      }
      const std::size_t n = std::min({pacer_.available(), controller_->bytes_until_flow_change(), kChunkBytes});
      if (n == 0) break;
      const WireRead r = wire_->read(buf, n);
      if (r.kind == WireRead::Kind::WouldBlock || r.kind == WireRead::Kind::NoSender) pacer_.line_idle();
      if (r.kind == WireRead::Kind::WouldBlock) break;
      if (r.kind == WireRead::Kind::NoSender) {
        if (connected_) controller_->sender_gone(sim);
        connected_ = false;
        break;
      }
      connected_ = true;
      if (r.kind == WireRead::Kind::Status) {
        if ((r.status & TIOCPKT_STOP) && controller_->xoff_in_force()) sender_stopped_ = true;
        if (r.status & TIOCPKT_START) sender_stopped_ = false;
        continue;
      }
      got = true;
      // A sender at other line settings: its characters arrive as framing errors (what a UART would see).
      if (!line_mismatch_told_) {
        if (const auto mismatch = wire_->sender_line_mismatch(options_.baud, options_.port.stop_bits)) {
          spdlog::warn("sim: {}: framing errors", *mismatch);
          controller_->line_error(*mismatch, sim);
          line_mismatch_told_ = true;
        }
      }
      // The chunk's last byte arrived when the line delivered it, not when we got round to reading it.
      const double arrived_sim = std::max(0.0, sim - pacer_.lateness_s(r.bytes) * options_.speed);
      pacer_.consume(r.bytes);
      const bool xoff_before = controller_->xoff_in_force();
      controller_->receive(buf, r.bytes, arrived_sim);
      flush_output();
      if (!xoff_before && controller_->xoff_in_force() && wire_->sender_obeys_xoff(options_.port.xoff_char))
        sender_stopped_ = true;  // its kernel stops at our XOFF; TIOCPKT_STOP confirms it
    }
    return got;
  }

  void flush_output() {
    const std::string out = controller_->take_output();
    if (out.empty() || !wire_->is_open()) return;
    for (char c : out)
      if (static_cast<unsigned char>(c) == options_.port.xon_char) sender_stopped_ = false;
    if (!wire_->write(out.data(), out.size())) spdlog::debug("sim: flow character not delivered");
  }

  void stop() {
    if (stopping_) return;
    stopping_ = true;
    boost::system::error_code ignored;
    timer_.cancel();
    signals_.cancel(ignored);
    if (master_.is_open()) master_.cancel(ignored);
    control_.reset();
    io_.stop();
  }

  SessionResult finish() {
    SessionResult result;
    result.final_state = snapshot();
    if (trace_) trace_->flush();
    if (program_) program_->commit();
    if (options_.report) common::write_file_atomically(*options_.report, to_json_line(result.final_state, true) + "\n");
    for (const auto& a : result.final_state.alarms)
      spdlog::warn("sim: alarm {} at block {}: {} ({})", a.number, a.block, a.text, a.reason);
    const bool bad = controller_->any_alarm() || controller_->power_off();
    result.exit_code = bad ? 1 : 0;
    return result;
  }

  SessionOptions options_;
  boost::asio::io_context io_;
  std::unique_ptr<WireEnd> wire_;
  boost::asio::posix::stream_descriptor master_;
  boost::asio::signal_set signals_;
  boost::asio::steady_timer timer_;
  WirePacer pacer_;
  std::unique_ptr<PtyLink> link_;
  std::unique_ptr<TraceWriter> trace_;
  std::unique_ptr<common::AtomicFileWriter> program_;
  std::unique_ptr<Controller> controller_;
  std::unique_ptr<ControlServer> control_;
  bool line_mismatch_told_ = false;  // the line alarm is raised once
  Clock::time_point start_ = Clock::now();
  double last_data_real_ = -1;
  double last_xon_real_ = 0;
  bool connected_ = false;
  bool sender_stopped_ = false;
  bool stopping_ = false;
  bool waiting_read_ = false;
};

}  // namespace

SessionResult run_sim_session(const SessionOptions& options, std::ostream& out) {
  // A reader of our stdout may stop after the port line; a closed pipe must not kill the control.
  std::signal(SIGPIPE, SIG_IGN);
  Session session(options, out);
  return session.run();
}

}  // namespace simulator
