#pragma once
// PtyLink: a symlink at a fixed path pointing at the pty slave (`sim --link /tmp/cnc1`), so a job can name a
// stable port. Removed by the destructor only if it still points at our slave (never someone else's file).
#include <filesystem>
#include <string>

namespace simulator {

class PtyLink {
 public:
  /// Creates `link` -> `target`; an existing symlink at `link` is replaced, any other file is an InputError.
  PtyLink(std::filesystem::path link, const std::string& target);
  ~PtyLink();
  PtyLink(const PtyLink&) = delete;
  PtyLink& operator=(const PtyLink&) = delete;
  const std::filesystem::path& path() const { return link_; }

 private:
  std::filesystem::path link_;
  std::string target_;
};

}  // namespace simulator
