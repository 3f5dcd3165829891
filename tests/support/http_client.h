#pragma once
// A minimal HTTP/1.1 client for tests of the service: one request per connection (Connection: close).
// POSIX and the standard library only, so every test suite can use it.
#include <string>

namespace test_support {

struct HttpReply {
  int status = 0;  // 0: no answer (refused, closed)
  std::string body;
};

/// `method` `path` to 127.0.0.1:`port` with an optional bearer token and body.
HttpReply http_request(int port, const std::string& method, const std::string& path, const std::string& token = "",
                       const std::string& body = "");

}  // namespace test_support
