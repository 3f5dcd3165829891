#include "simulator/pty/pty_link.h"

#include <system_error>

#include "common/error.h"

namespace simulator {

PtyLink::PtyLink(std::filesystem::path link, const std::string& target) : link_(std::move(link)), target_(target) {
  std::error_code ec;
  const auto status = std::filesystem::symlink_status(link_, ec);
  if (!ec && std::filesystem::exists(status)) {
    if (!std::filesystem::is_symlink(status))
      throw common::InputError("--link " + link_.string() + ": exists and is not a symlink");
    std::filesystem::remove(link_, ec);
  }
  std::filesystem::create_symlink(target_, link_, ec);
  if (ec) throw common::InputError("--link " + link_.string() + ": " + ec.message());
}

PtyLink::~PtyLink() {
  std::error_code ec;
  if (std::filesystem::is_symlink(link_, ec) && std::filesystem::read_symlink(link_, ec) == target_)
    std::filesystem::remove(link_, ec);
}

}  // namespace simulator
