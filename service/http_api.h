#pragma once
// HttpApi: the service's HTTP API (Boost.Beast, JSON), on the shop's event loop, every API request authenticated
// by the bearer token (Authorization: Bearer <token>), loopback unless the config opens it:
//
//   GET  /api/machines                 name, state, job, progress, the line executing (estimated) of each
//   POST /api/machines/NAME/jobs       body: the program -> 201 {"id": N}
//        ...?plan&scallop=H[&radius=R&strategy=S...]   body: an STL, planned as `plan` would, then queued
//        ...?plan&scallop=H&dryrun                    planned, then dry-run and verified first (`dryrun`)
//   GET  /api/jobs                     every job, newest first
//   GET  /api/jobs/ID                  state, blocks and bytes sent, XOFF holds, interruptions, restart point
//   POST /api/jobs/ID/resume           an interrupted job continues from its restart point
//   POST /api/jobs/ID/cancel           stops at a block boundary (the retract is the operator's)
//   GET  /api/jobs/ID/program          the program as uploaded
//   GET  /api/jobs/ID/path             its tool path for the 3D view (web_files.h)
//   GET  /api/jobs/ID/errormap         the error map (PNG) of a job planned with ?plan&dryrun
//   GET  /, /app.js, /style.css, /three.min.js   the browser view (no token: it asks for one)
//
// Refusals are 4xx with {"error": "<one line>"}: 401 no or wrong token, 404 unknown machine or job, 405 wrong
// method, 409 a job not in a state for it, 413 an upload over max_upload_mb, 422 a program the check refuses.
#include <cstdint>
#include <memory>
#include <string>

#include "service/shop_service.h"

namespace service {

/// What one request gets: status, content type and body (the routing, apart from the sockets).
struct ApiResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
};

/// Routes one request (method, target with query, Authorization header, body); pure apart from `shop`.
ApiResponse handle_request(ShopService& shop, const std::string& token, const std::string& method,
                           const std::string& target, const std::string& authorization, const std::string& body);

class HttpApi {
 public:
  /// Listens on the config's host and port (port 0: any free one, port() tells which) on shop.loop();
  /// throws RuntimeError. The shop must outlive it.
  HttpApi(ShopService& shop, std::string token);
  ~HttpApi();  // stops listening
  HttpApi(const HttpApi&) = delete;
  HttpApi& operator=(const HttpApi&) = delete;

  std::uint16_t port() const;

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
  std::uint16_t port_ = 0;
};

}  // namespace service
