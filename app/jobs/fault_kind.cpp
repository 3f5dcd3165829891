#include "app/jobs/fault_kind.h"

#include <sstream>

#include "common/error.h"

namespace app {
namespace {

struct KindName {
  FaultKind kind;
  const char* name;
};
constexpr KindName kKinds[] = {{FaultKind::LineCut, "line-cut"},
                               {FaultKind::Reset, "reset"},
                               {FaultKind::PowerOff, "power-off"},
                               {FaultKind::Kill, "sigkill"},
                               {FaultKind::Stop, "sigstop"},
                               {FaultKind::Noise, "noise"},
                               {FaultKind::JournalFull, "journal-full"},
                               {FaultKind::TruncatedJournal, "truncated-journal"},
                               {FaultKind::TwoFaults, "two-faults"}};

}  // namespace

const std::vector<FaultKind>& all_fault_kinds() {
  static const std::vector<FaultKind> kinds = [] {
    std::vector<FaultKind> k;
    for (const auto& kn : kKinds) k.push_back(kn.kind);
    return k;
  }();
  return kinds;
}

std::string to_string(FaultKind kind) {
  for (const auto& kn : kKinds)
    if (kn.kind == kind) return kn.name;
  return "?";
}

std::vector<FaultKind> parse_fault_kinds(const std::string& list) {
  if (list == "all") return all_fault_kinds();
  std::vector<FaultKind> kinds;
  std::istringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    bool found = false;
    for (const auto& kn : kKinds)
      if (name == kn.name) kinds.push_back(kn.kind), found = true;
    if (!found) {
      std::string names;
      for (const auto& kn : kKinds) names += std::string(names.empty() ? "" : ", ") + kn.name;
      throw common::InputError("--kinds: no fault kind '" + name + "' (all, or a comma list of: " + names + ")");
    }
  }
  if (kinds.empty()) throw common::InputError("--kinds: empty list");
  return kinds;
}

}  // namespace app
