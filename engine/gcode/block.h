#pragma once
// Block: the words of ONE line, as written, before any modal state is applied (grbl's gc_block vs gc_state).
// The parser fills it; ModalState::apply() validates it against the state and only then commits it.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace engine {

enum class BlockKind : std::uint8_t {
  Normal,  // words and/or a comment (may be empty: a blank line)
  Header,  // "%_N_NAME_MPF" (program_name holds NAME, program_suffix "MPF" or "SPF")
  Path,    // ";$PATH=/_N_MPF_DIR" (path holds "/_N_MPF_DIR")
};

// G word modal groups of the dialect. Non-modal G words (G4, G53, SUPA) live in `non_modal`.
enum class GGroup : std::uint8_t {
  Motion,      // G0 G1 G2 G3
  Plane,       // G17 G18 G19
  Distance,    // G90 G91
  Units,       // G70 G71 G700 G710
  FeedMode,    // G94 G95
  WorkOffset,  // G500 G54 G55 G56 G57
  PathMode,    // group 10: G60 exact stop, G64 continuous path, G641 with smoothing (ADIS= / ADISPOS=)
  StopWindow,  // group 12: G601 fine, G602 coarse exact-stop window
  RadiusComp,  // group 7: G40 G41 G42 (accepted; the path is not compensated)
  CornerMode,  // group 18: G450 arc, G451 intersection at outer corners under compensation
  Count
};
inline constexpr std::size_t kGGroupCount = static_cast<std::size_t>(GGroup::Count);

enum class NonModal : std::uint8_t { None, Dwell /*G4*/, MachineCoords /*G53*/, Supa /*SUPA*/ };

// Group 21: BRISK (the axes accelerate at their full rate, jerk unlimited) or SOFT (jerk-limited).
enum class Acceleration : std::uint8_t { Brisk, Soft };

// M words by group: spindle (M3 M4 M5), stop/end (M0 M1 M2 M17 M30), coolant (M7 M8 M9), tool change (M6).
enum class MGroup : std::uint8_t { Spindle, Stop, Coolant, ToolChange, Count };
inline constexpr std::size_t kMGroupCount = static_cast<std::size_t>(MGroup::Count);

template <class T>
struct Word {
  std::optional<T> value;
  std::size_t column = 0;  // 1-based column of the address letter
  explicit operator bool() const { return value.has_value(); }
  const T& operator*() const { return *value; }
};

// An address given by an R-parameter expression ("X=R1+2"): the text, evaluated by ModalState::apply with
// the R values in force (r_expression.h). Until then the word has no value.
struct ExpressionWord {
  std::string expression;
  std::size_t column = 0;
};

// "R<index>=<expression>": assigned in the order written, each seeing the ones before it.
struct RAssignment {
  std::size_t index = 0;
  std::string expression;
  std::size_t column = 0;
};

// A subprogram call: "L123 P2" calls %_N_L123_SPF twice, "CONTOUR P2" calls %_N_CONTOUR_SPF. It stands alone
// in its block but for N and P [P&O 2005, subroutines].
struct SubprogramCall {
  std::string name;  // upper case as written: "L123" (leading zeros count: L0123 is another program)
  std::size_t column = 0;
  bool by_name = false;  // "CONTOUR" rather than "L123"
};

// The real-valued addresses a block may give by expression.
enum class RealAddress : std::uint8_t { X, Y, Z, I, J, K, CR, F, S, ADIS, ADISPOS };

struct Block {
  BlockKind kind = BlockKind::Normal;
  std::size_t line_number = 0;             // 1-based line in the program
  std::size_t length_chars = 0;            // characters of the line as parsed (leader bytes and CR removed)
  Word<long> n;                            // N block number
  std::array<Word<int>, kGGroupCount> g;   // G code per modal group, e.g. g[Motion] = 1 for G1
  Word<NonModal> non_modal;                // G4 / G53 / SUPA
  std::array<Word<int>, kMGroupCount> m;   // M code per group
  Word<double> x, y, z;                    // axis words, in the unit of the units mode
  Word<double> i, j, k;                    // arc centre, incremental from the start point
  Word<double> cr;                         // CR= arc radius (negative: the arc of more than 180 degrees)
  Word<double> f;                          // feed (G94 mm/min, G95 mm/rev) or, with G4, dwell in s
  Word<double> s;                          // spindle speed rpm (with G4: dwell in revolutions, refused)
  Word<long> t;                            // tool number
  Word<long> d;                            // tool offset number
  Word<double> adis, adispos;              // ADIS= / ADISPOS=: G641's smoothing distance for feed / rapid moves
  Word<Acceleration> acceleration;         // SOFT / BRISK
  Word<bool> exact_stop_once;              // G9: this block ends at standstill whatever group 10 says
  std::optional<std::string> message;      // MSG("text") shows text on the control; MSG() (empty) clears it
  bool skippable = false;                  // "/" before the block: left out when the operator's block skip is on
  bool main_block = false;                 // ":" instead of N: a main block number (value in n)
  std::optional<SubprogramCall> call;      // L123 / NAME: run a stored subprogram (program_flow.h)
  Word<long> p;                            // P: the call's number of passes (1..9999; 1 when not given)
  Word<bool> subprogram_return;            // RET: the end of a subprogram, as M17
  std::vector<RAssignment> r_assignments;  // R1=5 R2=R1*2
  std::vector<std::pair<RealAddress, ExpressionWord>> expressions;  // addresses given as X=R1 (no value yet)
  std::string comment;         // text after ';' (without it); for a Path line the whole line
  std::string program_name;    // Header lines: NAME of %_N_NAME_MPF
  std::string program_suffix;  // Header lines: "MPF" or "SPF"
  std::string path;            // Path lines: the value after ";$PATH="

  /// True when the block has any G/M/axis/technology word (not only a comment, header or nothing).
  bool has_words() const;
  /// True when X, Y or Z is programmed (as a number or an expression).
  bool has_axis_words() const;
  /// True when `address` is given by an expression.
  bool has_expression(RealAddress address) const;
  /// The word of a real address (X .. ADISPOS=).
  Word<double>& real_word(RealAddress address);
  Word<int>& g_word(GGroup group) { return g[static_cast<std::size_t>(group)]; }
  const Word<int>& g_word(GGroup group) const { return g[static_cast<std::size_t>(group)]; }
  Word<int>& m_word(MGroup group) { return m[static_cast<std::size_t>(group)]; }
  const Word<int>& m_word(MGroup group) const { return m[static_cast<std::size_t>(group)]; }
};

/// The resume index k of a ";RESUME k" comment written by the post-processor, or -1 for other comments.
long resume_index_of_comment(const std::string& comment);

}  // namespace engine
