#pragma once
// The fault campaign's kinds of fault, by the names `bench faults --kinds` takes.
#include <string>
#include <vector>

namespace app {

enum class FaultKind { LineCut, Reset, PowerOff, Kill, Stop, Noise, JournalFull, TruncatedJournal, TwoFaults };

/// All kinds, in the order `--kinds all` runs them.
const std::vector<FaultKind>& all_fault_kinds();
/// The kind's name: line-cut, reset, power-off, sigkill, sigstop, noise, journal-full, truncated-journal,
/// two-faults.
std::string to_string(FaultKind kind);
/// "all" or a comma list of kind names; InputError naming a bad one and listing the others.
std::vector<FaultKind> parse_fault_kinds(const std::string& list);

}  // namespace app
