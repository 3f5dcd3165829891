// `spiraldnc receive`: a program the control sends, stored as it was sent. The control is the simulator in
// send mode (its own process, on a pty) or a plain pyserial sender through a null-modem pair of ptys.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "support/null_modem.h"
#include "support/pty_sim.h"
#include "support/temp_dir.h"

namespace {

using test_support::run_command;
using test_support::spiraldnc_binary;

std::string write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

TEST(ReceiveCommand, StoresWhatTheSimulatorSendsIdenticallyAtTheLineRate) {
  test_support::TempDir dir;
  const std::string program = test_support::make_test_program(1500, 0.2, 1500);  // about 40 KB
  const std::string sent = write_file(dir.path() / "sent.mpf", program);
  test_support::SimProcess sim({"--mode", "send", "--program", sent, "--baud", "115200"});
  const auto got = dir.path() / "got.mpf";
  const auto r =
      run_command(spiraldnc_binary() + " receive --port " + sim.port() + " --baud 115200 -o " + got.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test_support::slurp(got.string()), program) << "CR LF and the leader are gone, nothing else";
  EXPECT_NE(r.out.find("ended by the end-of-transmission character"), std::string::npos) << r.out;
  // The simulator paces at 11520 B/s; what the receiver measured from first to last byte is printed.
  const auto at = r.out.find(" % of the line rate");
  ASSERT_NE(at, std::string::npos) << r.out;
  const double pct = std::stod(r.out.substr(r.out.rfind('(', at) + 1));
  EXPECT_GE(pct, 97.0) << r.out;
  EXPECT_EQ(sim.wait(10), 0) << sim.stderr_text();
}

TEST(ReceiveCommand, StoresWhatAPyserialSenderSendsAndEndsByTheIdleTimeout) {
  test_support::TempDir dir;
  const std::string program = test_support::make_test_program(400, 0.2, 1500);
  const std::string sent = write_file(dir.path() / "sent.mpf", program);
  // A plain sender: CR LF line ends, no EOT (the receiver ends by its idle timeout), XON/XOFF in its kernel.
  const std::string script = write_file(dir.path() / "send.py",
                                        "import serial, sys, time\n"
                                        "s = serial.Serial(sys.argv[1], 115200, xonxoff=True, timeout=5)\n"
                                        "time.sleep(0.5)\n"
                                        "data = open(sys.argv[2], 'rb').read().replace(b'\\n', b'\\r\\n')\n"
                                        "s.write(b'\\x00' * 8 + data)\n"
                                        "s.flush()\n"
                                        "time.sleep(3)\n");
  test_support::NullModem cable;
  const auto sender = dir.path() / "sender.log";
  ASSERT_EQ(std::system(
                ("/usr/bin/python3 " + script + " " + cable.end_a() + " " + sent + " > " + sender.string() + " 2>&1 &")
                    .c_str()),
            0);
  const auto got = dir.path() / "got.mpf";
  const auto r = run_command(spiraldnc_binary() + " receive --port " + cable.end_b() + " --timeout 1 --wait 20 -o " +
                             got.string());
  ASSERT_EQ(r.exit_code, 0) << r.err << test_support::slurp(sender.string());
  EXPECT_EQ(test_support::slurp(got.string()), program);
  EXPECT_NE(r.out.find("ended by the idle timeout"), std::string::npos) << r.out;
}

TEST(ReceiveCommand, AProgramTheDialectRefusesIsStoredAndNamedWithLineAndColumn) {
  test_support::TempDir dir;
  const std::string sent = write_file(dir.path() / "bad.mpf", "%_N_BAD_MPF\nN10 G90\nN20 G1 X1 Q5 F100\nM30\n");
  test_support::SimProcess sim({"--mode", "send", "--program", sent, "--baud", "115200"});
  const auto got = dir.path() / "got.mpf";
  const auto r =
      run_command(spiraldnc_binary() + " receive --port " + sim.port() + " --baud 115200 -o " + got.string());
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(got.string() + ":3:"), std::string::npos) << r.err;
  EXPECT_EQ(test_support::slurp(got.string()), "%_N_BAD_MPF\nN10 G90\nN20 G1 X1 Q5 F100\nM30\n");
}

TEST(ReceiveCommand, NothingFromTheControlWithinTheWaitIsARuntimeFault) {
  test_support::NullModem cable;
  test_support::TempDir dir;
  const auto r = run_command(spiraldnc_binary() + " receive --port " + cable.end_b() + " --wait 0.5 -o " +
                             (dir.path() / "none.mpf").string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("no data from the control within"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "none.mpf"));
}

TEST(ReceiveCommand, BadOptionsAndAPortThatIsNoTtyExitTwoNamingThem) {
  test_support::TempDir dir;
  const std::string out = " -o " + (dir.path() / "x.mpf").string();
  const auto timeout = run_command(spiraldnc_binary() + " receive --port /dev/null --timeout 0" + out);
  EXPECT_EQ(timeout.exit_code, 2);
  EXPECT_NE(timeout.err.find("--timeout"), std::string::npos) << timeout.err;
  const auto baud = run_command(spiraldnc_binary() + " receive --port /dev/null --baud 12345" + out);
  EXPECT_EQ(baud.exit_code, 2);
  EXPECT_NE(baud.err.find("--baud 12345"), std::string::npos) << baud.err;
  const auto not_tty = run_command(spiraldnc_binary() + " receive --port " + (dir.path() / "plain").string() + out);
  EXPECT_EQ(not_tty.exit_code, 2);
  EXPECT_NE(not_tty.err.find("plain"), std::string::npos) << not_tty.err;
  const auto bench = run_command(spiraldnc_binary() + " bench receive --baud 12345");
  EXPECT_EQ(bench.exit_code, 2);
  EXPECT_NE(bench.err.find("--baud 12345"), std::string::npos) << bench.err;
}

TEST(ReceiveCommand, SimSendModeNeedsAProgram) {
  const auto r = run_command(spiraldnc_binary() + " sim --mode send");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--program"), std::string::npos) << r.err;
}

}  // namespace
