#include "simulator/session/control_server.h"

#include <cstdlib>
#include <memory>
#include <system_error>

#include "common/error.h"

namespace simulator {
namespace {

using boost::asio::local::stream_protocol;

// One client: read a line, write the answer, repeat until the client closes.
class ControlClient : public std::enable_shared_from_this<ControlClient> {
 public:
  ControlClient(stream_protocol::socket socket, const PanelActions& panel)
      : socket_(std::move(socket)), panel_(panel) {}
  void start() { do_read(); }

 private:
  void do_read() {
    auto self = shared_from_this();
    boost::asio::async_read_until(socket_, boost::asio::dynamic_buffer(input_, 4096), '\n',
                                  [self](boost::system::error_code ec, std::size_t n) {
                                    if (ec) return;
                                    std::string line = self->input_.substr(0, n - 1);
                                    self->input_.erase(0, n);
                                    if (!line.empty() && line.back() == '\r') line.pop_back();
                                    self->output_ = answer_request(line, self->panel_) + "\n";
                                    self->do_write();
                                  });
  }
  void do_write() {
    auto self = shared_from_this();
    boost::asio::async_write(socket_, boost::asio::buffer(output_), [self](boost::system::error_code ec, std::size_t) {
      if (!ec) self->do_read();
    });
  }
  stream_protocol::socket socket_;
  PanelActions panel_;
  std::string input_;
  std::string output_;
};

}  // namespace

std::string answer_request(const std::string& line, const PanelActions& panel) {
  if (line.rfind("override", 0) == 0) {
    // "override PCT": the operator's feed override switch, 0 to 120 %.
    const std::string value = line.substr(8);
    char* end = nullptr;
    const double pct = std::strtod(value.c_str(), &end);
    const bool rest_blank = end && std::string(end).find_first_not_of(" \t") == std::string::npos;
    if (value.find_first_not_of(" \t") == std::string::npos || !rest_blank || !(pct >= 0 && pct <= 120))
      return "{\"error\":\"override needs a percentage from 0 to 120\"}";
    panel.set_override(pct);
    return panel.answer(false);
  }
  std::string word;
  for (char c : line)
    if (c != ' ' && c != '\t' && c != '"' && c != '{' && c != '}') word.push_back(c);
  if (word.empty() || word == "state" || word == "request:state") return panel.answer(false);
  if (word == "report" || word == "request:report") return panel.answer(true);
  // The panel's keys: NC Stop, NC Start, RESET.
  const std::pair<const char*, const std::function<void()>*> keys[] = {
      {"stop", &panel.cycle_stop}, {"start", &panel.cycle_start}, {"reset", &panel.reset}};
  for (const auto& [name, action] : keys) {
    if (word == name) {
      (*action)();
      return panel.answer(false);
    }
  }
  std::string quoted;
  for (char c : line.substr(0, 64))
    if (c >= 0x20 && c < 0x7f && c != '"' && c != '\\') quoted.push_back(c);
  return "{\"error\":\"unknown request '" + quoted + "' (state, report, override PCT, stop, start, reset)\"}";
}

ControlServer::ControlServer(boost::asio::io_context& io, std::filesystem::path path, PanelActions panel)
    : path_(std::move(path)), panel_(std::move(panel)), acceptor_(io) {
  std::error_code ec;
  if (std::filesystem::is_socket(path_, ec)) std::filesystem::remove(path_, ec);
  try {
    acceptor_.open(stream_protocol());
    acceptor_.bind(stream_protocol::endpoint(path_.string()));
    acceptor_.listen();
  } catch (const boost::system::system_error& e) {
    throw common::InputError("--control " + path_.string() + ": " + e.code().message());
  }
  do_accept();
}

ControlServer::~ControlServer() {
  boost::system::error_code ignored;
  acceptor_.close(ignored);
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

void ControlServer::do_accept() {
  acceptor_.async_accept([this](boost::system::error_code ec, stream_protocol::socket socket) {
    if (ec) return;  // closed at exit
    std::make_shared<ControlClient>(std::move(socket), panel_)->start();
    do_accept();
  });
}

}  // namespace simulator
