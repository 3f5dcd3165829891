#include "service/http_api.h"

#include <utility>  // before Asio: Boost 1.74 awaitable.hpp uses std::exchange without it

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <fstream>
#include <future>
#include <map>
#include <optional>
#include <sstream>

#include "common/error.h"
#include "service/web_files.h"

namespace service {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;
using nlohmann::json;

ApiResponse error(int status, const std::string& reason) {
  return {status, "application/json", json{{"error", reason}}.dump()};
}
ApiResponse ok_json(const json& j, int status = 200) { return {status, "application/json", j.dump()}; }

// Compares in time independent of where the strings differ (the length may show).
bool same_token(const std::string& given, const std::string& token) {
  if (token.empty() || given.size() != token.size()) return false;
  unsigned diff = 0;
  for (std::size_t i = 0; i < token.size(); ++i)
    diff |= static_cast<unsigned char>(given[i]) ^ static_cast<unsigned char>(token[i]);
  return diff == 0;
}

std::string file_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

json job_json(const JobEntry& j) {
  json out{{"id", j.id},
           {"machine", j.machine},
           {"state", to_string(j.state)},
           {"created_utc", j.created_utc},
           {"updated_utc", j.updated_utc},
           {"blocks_sent", j.blocks_sent},
           {"bytes_sent", j.bytes_sent},
           {"xoff_holds", j.xoff_holds},
           {"interruptions", j.interruptions},
           {"reason", j.reason}};
  out["restart_line"] = j.restart_line ? json(*j.restart_line) : json(nullptr);
  out["line_fraction"] = j.line_fraction ? json(*j.line_fraction) : json(nullptr);
  out["dryrun"] = j.dryrun.summary.empty() ? json(nullptr) : json(j.dryrun.summary);
  out["errormap"] = !j.dryrun.errormap.empty();
  return out;
}

json machine_json(const MachineStatus& m) {
  const auto& p = m.progress;
  json out{{"name", m.name},
           {"state", m.state},
           {"reason", m.reason},
           {"xoff_holds", p.xoff_count},
           {"blocks_sent", p.blocks_written},
           {"bytes_sent", p.wire_bytes}};
  out["job"] = m.job ? json(*m.job) : json(nullptr);
  out["progress"] = p.total_wire_bytes ? json(double(p.wire_bytes) / double(p.total_wire_bytes)) : json(nullptr);
  // While a job streams: the earliest line its control may be executing (a reload buffer behind the line).
  const bool sending = m.state == "streaming" || m.state == "held";
  out["executing_line"] = sending && p.executing_line ? json(p.executing_line) : json(nullptr);
  return out;
}

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(path);
  while (std::getline(in, part, '/'))
    if (!part.empty()) parts.push_back(part);
  return parts;
}

std::optional<std::int64_t> job_id(const std::string& text) {
  if (text.empty() || text.size() > 18 || text.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  return std::stoll(text);
}

ApiResponse from_refusal(const std::optional<Refusal>& r, std::int64_t id, ShopService& shop) {
  if (r) return error(r->http_status, r->reason);
  return ok_json(job_json(*shop.job(id)));
}

}  // namespace

ApiResponse handle_request(ShopService& shop, const std::string& token, const std::string& method,
                           const std::string& target, const std::string& authorization, const std::string& body) {
  const std::string path = target.substr(0, target.find('?'));
  const std::vector<std::string> p = split_path(path);
  if (p.empty() || p[0] != "api") {  // the browser view: its files need no token, its data does
    if (method != "GET") return error(405, "GET only");
    if (auto file = web_file(path)) return {200, file->content_type, std::move(file->body)};
    return error(404, "no such page: " + path);
  }
  const std::string bearer = "Bearer ";
  if (authorization.compare(0, bearer.size(), bearer) != 0 || !same_token(authorization.substr(bearer.size()), token))
    return error(401, "a bearer token is required (Authorization: Bearer <token>)");
  const bool get = method == "GET", post = method == "POST";
  std::map<std::string, std::string> query;
  if (const auto q = target.find('?'); q != std::string::npos) {
    std::istringstream in(target.substr(q + 1));
    for (std::string pair; std::getline(in, pair, '&');) {
      const auto eq = pair.find('=');
      query[pair.substr(0, eq)] = eq == std::string::npos ? "" : pair.substr(eq + 1);
    }
    const bool planning = p.size() == 4 && p[1] == "machines" && p[3] == "jobs" && query.count("plan");
    if (!planning) return error(400, "no query parameters are taken here: " + target);
  }
  if (p.size() == 2 && p[1] == "machines") {
    if (!get) return error(405, "GET only");
    json list = json::array();
    for (const MachineStatus& m : shop.machines()) list.push_back(machine_json(m));
    return ok_json(list);
  }
  if (p.size() == 4 && p[1] == "machines" && p[3] == "jobs") {
    if (!post) return error(405, "POST only");
    if (query.count("plan")) {  // ?plan&scallop=0.05&radius=3...: the body is a mesh
      query.erase("plan");
      const auto planned = shop.submit_mesh(p[2], body, query);
      if (const auto* refused = std::get_if<Refusal>(&planned)) return error(refused->http_status, refused->reason);
      return ok_json(json{{"id", std::get<std::int64_t>(planned)}}, 201);
    }
    const auto submitted = shop.submit(p[2], body);
    if (const auto* refused = std::get_if<Refusal>(&submitted)) return error(refused->http_status, refused->reason);
    const std::int64_t id = std::get<std::int64_t>(submitted);
    return ok_json(json{{"id", id}}, 201);
  }
  if (p.size() == 2 && p[1] == "jobs") {
    if (!get) return error(405, "GET only");
    json list = json::array();
    for (const JobEntry& j : shop.jobs()) list.push_back(job_json(j));
    return ok_json(list);
  }
  if (p.size() >= 3 && p[1] == "jobs") {
    const auto id = job_id(p[2]);
    if (!id) return error(404, "no job '" + p[2] + "'");
    const auto j = shop.job(*id);
    if (!j) return error(404, "no job " + p[2]);
    if (p.size() == 3) return get ? ok_json(job_json(*j)) : error(405, "GET only");
    if (p.size() == 4 && p[3] == "resume")
      return post ? from_refusal(shop.resume(*id), *id, shop) : error(405, "POST only");
    if (p.size() == 4 && p[3] == "cancel")
      return post ? from_refusal(shop.cancel(*id), *id, shop) : error(405, "POST only");
    if (p.size() == 4 && p[3] == "path") {
      if (!get) return error(405, "GET only");
      try {
        return ok_json(json::parse(path_json(j->program.string())));
      } catch (const common::InputError& e) {
        return error(422, e.what());
      }
    }
    if (p.size() == 4 && p[3] == "program") {
      if (!get) return error(405, "GET only");
      return {200, "text/plain; charset=us-ascii", file_text(j->program)};
    }
    if (p.size() == 4 && p[3] == "errormap") {
      if (!get) return error(405, "GET only");
      if (j->dryrun.errormap.empty()) return error(404, "job " + p[2] + " had no dry run");
      return {200, "image/png", file_text(j->dryrun.errormap)};
    }
  }
  return error(404, "no such endpoint: " + method + " " + path);
}

// The listener and its connections, on the shop's event loop: each connection a strand, each request's work
// (a check, a plan, the store) in the work pool, so a slow upload never delays a machine's line.
struct HttpApi::Impl : std::enable_shared_from_this<HttpApi::Impl> {
  ShopService& shop;
  std::string token;
  tcp::acceptor acceptor;

  Impl(ShopService& s, std::string t) : shop(s), token(std::move(t)), acceptor(asio::make_strand(s.loop().loop())) {}

  void accept() {
    acceptor.async_accept(asio::make_strand(shop.loop().loop()),
                          [self = shared_from_this()](beast::error_code ec, tcp::socket socket) {
                            if (ec) return;  // the acceptor closed: shutting down
                            std::make_shared<Session>(self, std::move(socket))->read();
                            self->accept();
                          });
  }

  // One connection: request after request (keep-alive) until the client closes.
  struct Session : std::enable_shared_from_this<Session> {
    std::shared_ptr<Impl> api;
    beast::tcp_stream stream;
    beast::flat_buffer buffer;
    std::optional<http::request_parser<http::string_body>> parser;
    http::response<http::string_body> response;

    Session(std::shared_ptr<Impl> a, tcp::socket s) : api(std::move(a)), stream(std::move(s)) {}

    void read() {
      parser.emplace();
      parser->body_limit(api->shop.config().service.max_upload_bytes + 4096);
      stream.expires_after(std::chrono::seconds(60));
      http::async_read(stream, buffer, *parser,
                       [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
    }

    void on_read(beast::error_code ec) {
      if (ec == http::error::end_of_stream || ec == beast::error::timeout) return;
      if (ec == http::error::body_limit) {
        respond(error(413, "the upload is over the limit of " +
                               std::to_string(api->shop.config().service.max_upload_bytes) + " bytes"),
                false);
        return;
      }
      if (ec) return;
      stream.expires_never();  // the work may take a while (planning a mesh); the answer goes out after it
      asio::post(api->shop.loop().work(), [self = shared_from_this()] {
        const auto& req = self->parser->get();
        ApiResponse r;
        try {
          r = handle_request(self->api->shop, self->api->token, std::string(req.method_string()),
                             std::string(req.target()), std::string(req[http::field::authorization]), req.body());
        } catch (const std::exception& e) {
          r = error(500, e.what());
        }
        const bool keep = req.keep_alive();
        asio::post(self->stream.get_executor(),
                   [self, r = std::move(r), keep]() mutable { self->respond(std::move(r), keep); });
      });
    }

    void respond(ApiResponse r, bool keep) {
      response = {};
      response.result(static_cast<http::status>(r.status));
      response.version(11);
      response.set(http::field::server, "spiraldnc");
      response.set(http::field::content_type, r.content_type);
      response.keep_alive(keep);
      response.body() = std::move(r.body);
      response.prepare_payload();
      stream.expires_after(std::chrono::seconds(60));
      http::async_write(stream, response, [self = shared_from_this(), keep](beast::error_code wec, std::size_t) {
        if (!wec && keep)
          self->read();
        else
          self->stream.socket().shutdown(tcp::socket::shutdown_send, wec);
      });
    }
  };
};

HttpApi::HttpApi(ShopService& shop, std::string token) : impl_(std::make_shared<Impl>(shop, std::move(token))) {
  const ServiceSettings& s = shop.config().service;
  try {
    const tcp::endpoint at(asio::ip::make_address(s.listen_host), s.listen_port);
    impl_->acceptor.open(at.protocol());
    impl_->acceptor.set_option(asio::socket_base::reuse_address(true));
    impl_->acceptor.bind(at);
    impl_->acceptor.listen();
  } catch (const std::exception& e) {
    throw common::RuntimeError("service.listen " + s.listen_host + ":" + std::to_string(s.listen_port) +
                               ": cannot listen (" + e.what() + ")");
  }
  port_ = impl_->acceptor.local_endpoint().port();
  impl_->accept();
}

HttpApi::~HttpApi() {
  // Closed on its strand; connections still open end with the loop (each holds what it needs).
  std::promise<void> closed;
  asio::post(impl_->acceptor.get_executor(), [impl = impl_, &closed] {
    beast::error_code ignored;
    impl->acceptor.close(ignored);
    closed.set_value();
  });
  closed.get_future().wait_for(std::chrono::seconds(5));
}

std::uint16_t HttpApi::port() const { return port_; }

}  // namespace service
