#include "service/job_store.h"

#include <sqlite3.h>

#include <array>
#include <chrono>
#include <ctime>

#include "common/error.h"

namespace service {
namespace {

constexpr std::array<const char*, 7> kStateNames = {"queued",      "streaming", "held",  "completed",
                                                    "interrupted", "cancelled", "failed"};

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// One prepared statement, finalized on scope exit; errors name the database file.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::filesystem::path& file) : db_(db), file_(file) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK) fail("prepare");
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, std::int64_t v) { return check(sqlite3_bind_int64(stmt_, i, v)); }
  Statement& bind(int i, const std::string& v) {
    return check(sqlite3_bind_text(stmt_, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT));
  }
  Statement& bind_null(int i) { return check(sqlite3_bind_null(stmt_, i)); }
  /// True while rows come; throws on an error.
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) fail("step");
    return false;
  }
  std::int64_t integer(int col) const { return sqlite3_column_int64(stmt_, col); }
  double real(int col) const { return sqlite3_column_double(stmt_, col); }
  Statement& bind_real(int i, double v) { return check(sqlite3_bind_double(stmt_, i, v)); }
  bool is_null(int col) const { return sqlite3_column_type(stmt_, col) == SQLITE_NULL; }
  std::string text(int col) const {
    const auto* p = sqlite3_column_text(stmt_, col);
    return p ? reinterpret_cast<const char*>(p) : "";
  }

 private:
  Statement& check(int rc) {
    if (rc != SQLITE_OK) fail("bind");
    return *this;
  }
  [[noreturn]] void fail(const char* what) const {
    throw common::RuntimeError(file_.string() + ": SQLite " + what + ": " + sqlite3_errmsg(db_));
  }
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
  const std::filesystem::path& file_;
};

constexpr const char* kColumns =
    "id, machine, state, program, journal, created_utc, updated_utc, blocks_sent, bytes_sent, xoff_holds, "
    "interruptions, restart_line, reason, line_fraction, dryrun, errormap";

JobEntry row(const Statement& s) {
  JobEntry e;
  e.id = s.integer(0);
  e.machine = s.text(1);
  e.state = job_state_from(s.text(2)).value_or(JobState::Failed);
  e.program = s.text(3);
  e.journal = s.text(4);
  e.created_utc = s.text(5);
  e.updated_utc = s.text(6);
  e.blocks_sent = static_cast<std::uint64_t>(s.integer(7));
  e.bytes_sent = static_cast<std::uint64_t>(s.integer(8));
  e.xoff_holds = static_cast<std::uint64_t>(s.integer(9));
  e.interruptions = static_cast<std::uint32_t>(s.integer(10));
  if (!s.is_null(11)) e.restart_line = s.integer(11);
  e.reason = s.text(12);
  if (!s.is_null(13)) e.line_fraction = s.real(13);
  e.dryrun.summary = s.text(14);
  e.dryrun.errormap = s.text(15);
  return e;
}

}  // namespace

const char* to_string(JobState state) { return kStateNames[static_cast<std::size_t>(state)]; }

std::optional<JobState> job_state_from(const std::string& text) {
  for (std::size_t i = 0; i < kStateNames.size(); ++i)
    if (text == kStateNames[i]) return static_cast<JobState>(i);
  return std::nullopt;
}

JobStore::JobStore(const std::filesystem::path& file) : file_(file) {
  if (sqlite3_open_v2(file.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX,
                      nullptr) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw common::RuntimeError(file.string() + ": cannot open the job database (" + why + ")");
  }
  sqlite3_busy_timeout(db_, 5000);
  exec("PRAGMA journal_mode=WAL");
  exec("PRAGMA synchronous=FULL");  // a committed state change survives a power loss
  exec(
      "CREATE TABLE IF NOT EXISTS jobs ("
      "id INTEGER PRIMARY KEY AUTOINCREMENT, machine TEXT NOT NULL, state TEXT NOT NULL, program TEXT NOT NULL, "
      "journal TEXT NOT NULL, created_utc TEXT NOT NULL, updated_utc TEXT NOT NULL, "
      "blocks_sent INTEGER NOT NULL DEFAULT 0, bytes_sent INTEGER NOT NULL DEFAULT 0, "
      "xoff_holds INTEGER NOT NULL DEFAULT 0, interruptions INTEGER NOT NULL DEFAULT 0, restart_line INTEGER, "
      "reason TEXT NOT NULL DEFAULT '', line_fraction REAL, dryrun TEXT NOT NULL DEFAULT '', "
      "errormap TEXT NOT NULL DEFAULT '')");
  exec("CREATE INDEX IF NOT EXISTS jobs_by_machine ON jobs (machine, state, id)");
  add_missing_columns();
}

// A database written before the dry-run columns existed gains them (its jobs had no dry run).
void JobStore::add_missing_columns() {
  bool has_dryrun = false;
  {
    Statement s(db_, "PRAGMA table_info(jobs)", file_);
    while (s.step()) has_dryrun = has_dryrun || s.text(1) == "dryrun";
  }
  if (has_dryrun) return;
  exec("BEGIN IMMEDIATE");
  exec("ALTER TABLE jobs ADD COLUMN dryrun TEXT NOT NULL DEFAULT ''");
  exec("ALTER TABLE jobs ADD COLUMN errormap TEXT NOT NULL DEFAULT ''");
  exec("COMMIT");
}

JobStore::~JobStore() { sqlite3_close(db_); }

void JobStore::exec(const char* sql) const {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string why = error ? error : "unknown error";
    sqlite3_free(error);
    throw common::RuntimeError(file_.string() + ": SQLite: " + why);
  }
}

std::int64_t JobStore::add(const std::string& machine, const std::filesystem::path& program,
                           const std::filesystem::path& journal) {
  const std::string now = utc_now();
  Statement s(db_,
              "INSERT INTO jobs (machine, state, program, journal, created_utc, updated_utc) VALUES (?, ?, ?, ?, ?, ?)",
              file_);
  s.bind(1, machine).bind(2, std::string(to_string(JobState::Queued))).bind(3, program.string());
  s.bind(4, journal.string()).bind(5, now).bind(6, now);
  s.step();
  return sqlite3_last_insert_rowid(db_);
}

void JobStore::set_state(std::int64_t id, JobState state, const std::string& reason,
                         std::optional<std::int64_t> restart_line) {
  Statement s(db_,
              "UPDATE jobs SET state = ?, reason = ?, updated_utc = ?, restart_line = ?, "
              "interruptions = interruptions + ? WHERE id = ?",
              file_);
  s.bind(1, std::string(to_string(state))).bind(2, reason).bind(3, utc_now());
  if (restart_line)
    s.bind(4, *restart_line);
  else
    s.bind_null(4);
  s.bind(5, std::int64_t{state == JobState::Interrupted ? 1 : 0}).bind(6, id);
  s.step();
}

void JobStore::set_progress(std::int64_t id, const JobProgress& p) {
  Statement s(db_, "UPDATE jobs SET blocks_sent = ?, bytes_sent = ?, xoff_holds = ?, updated_utc = ? WHERE id = ?",
              file_);
  s.bind(1, static_cast<std::int64_t>(p.blocks_sent)).bind(2, static_cast<std::int64_t>(p.bytes_sent));
  s.bind(3, static_cast<std::int64_t>(p.xoff_holds)).bind(4, utc_now()).bind(5, id);
  s.step();
}

void JobStore::set_line_fraction(std::int64_t id, double fraction) {
  Statement s(db_, "UPDATE jobs SET line_fraction = ? WHERE id = ?", file_);
  s.bind_real(1, fraction).bind(2, id);
  s.step();
}

void JobStore::set_dryrun(std::int64_t id, const DryRunRecord& dryrun) {
  Statement s(db_, "UPDATE jobs SET dryrun = ?, errormap = ?, updated_utc = ? WHERE id = ?", file_);
  s.bind(1, dryrun.summary).bind(2, dryrun.errormap.string()).bind(3, utc_now()).bind(4, id);
  s.step();
}

std::vector<JobEntry> JobStore::query(const std::string& where, std::int64_t bind_id,
                                      const std::string& bind_text) const {
  Statement s(db_, std::string("SELECT ") + kColumns + " FROM jobs " + where, file_);
  if (where.find("id = ?") != std::string::npos) s.bind(1, bind_id);
  if (where.find("machine = ?") != std::string::npos) s.bind(1, bind_text);
  std::vector<JobEntry> out;
  while (s.step()) out.push_back(row(s));
  return out;
}

std::optional<JobEntry> JobStore::get(std::int64_t id) const {
  auto rows = query("WHERE id = ?", id, "");
  if (rows.empty()) return std::nullopt;
  return rows.front();
}

std::vector<JobEntry> JobStore::list(const std::optional<std::string>& machine) const {
  return machine ? query("WHERE machine = ? ORDER BY id DESC", 0, *machine) : query("ORDER BY id DESC", 0, "");
}

std::int64_t JobStore::newest_id() const {
  Statement s(db_, "SELECT COALESCE(MAX(id), 0) FROM jobs", file_);
  return s.step() ? s.integer(0) : 0;
}

std::optional<JobEntry> JobStore::next_queued(const std::string& machine) const {
  auto rows = query("WHERE machine = ? AND state = 'queued' ORDER BY id LIMIT 1", 0, machine);
  if (rows.empty()) return std::nullopt;
  return rows.front();
}

std::vector<JobEntry> JobStore::left_running() const {
  return query("WHERE state IN ('streaming', 'held') ORDER BY id", 0, "");
}

std::string JobStore::integrity_check() const {
  Statement s(db_, "PRAGMA integrity_check", file_);
  std::string out;
  while (s.step()) out += (out.empty() ? "" : "; ") + s.text(0);
  return out;
}

}  // namespace service
