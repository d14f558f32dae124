#include "experiments/result_store.h"

#include "engine/input_error.h"

#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace griplab::experiments {
namespace {

/// Written into meta as "format"; bump when the schema changes.
constexpr std::string_view kFormat = "griplab-results-1";

/// trials columns before the parameter columns p0, p1, ...; the order of bind/read below.
constexpr std::string_view kFixedColumns =
    "trial, grp, seed, object, policy, outcome, slipped, damaged, peak_grip_N, final_grip_N, "
    "peak_contact_N, slip_mm, lift_mm, sim_s, wall_s, invalid_reason";
constexpr int kFixedColumnCount = 16;

std::string measure_column(std::size_t index) {
  std::string name = "m";
  name += std::to_string(index);
  return name;
}

/// `name` as an SQL identifier in double quotes.
std::string quoted_identifier(const std::string& name) {
  std::string quoted = "\"";
  for (const char c : name) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string parameter_column(std::size_t index) {
  std::string name = "p";  // (not "p" + to_string: GCC 12 -Wrestrict false positive)
  name += std::to_string(index);
  return name;
}

/// Owns one prepared statement; resets it on scope exit so an exception leaves it reusable.
class Statement final {
 public:
  Statement() = default;
  Statement(sqlite3* db, const std::string& sql) {
    if (sqlite3_prepare_v2(db, sql.c_str(), static_cast<int>(sql.size()), &stmt_, nullptr) !=
        SQLITE_OK) {
      const std::string message = sqlite3_errmsg(db);
      sqlite3_finalize(stmt_);
      throw std::runtime_error("SQLite: cannot prepare \"" + sql + "\": " + message);
    }
  }
  Statement(Statement&& other) noexcept : stmt_(std::exchange(other.stmt_, nullptr)) {}
  Statement& operator=(Statement&& other) noexcept {
    std::swap(stmt_, other.stmt_);
    return *this;
  }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  ~Statement() { sqlite3_finalize(stmt_); }

  [[nodiscard]] sqlite3_stmt* get() const { return stmt_; }

 private:
  sqlite3_stmt* stmt_ = nullptr;
};

/// Resets a statement (and clears its bindings) when leaving a scope.
class ResetOnExit final {
 public:
  explicit ResetOnExit(sqlite3_stmt* stmt) : stmt_(stmt) {}
  ResetOnExit(const ResetOnExit&) = delete;
  ResetOnExit& operator=(const ResetOnExit&) = delete;
  ~ResetOnExit() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }

 private:
  sqlite3_stmt* stmt_;
};

std::string json_list(const std::vector<std::string>& items) { return nlohmann::json(items).dump(); }

std::vector<std::string> parse_json_list(const std::string& text) {
  return nlohmann::json::parse(text).get<std::vector<std::string>>();
}

std::int64_t to_sql_int(std::uint64_t value) { return static_cast<std::int64_t>(value); }
std::uint64_t from_sql_int(std::int64_t value) { return static_cast<std::uint64_t>(value); }

void bind_text(sqlite3_stmt* stmt, int column, std::string_view text) {
  sqlite3_bind_text(stmt, column, text.data(), static_cast<int>(text.size()), SQLITE_STATIC);
}

std::string column_text(sqlite3_stmt* stmt, int column) {
  const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(stmt, column));
  const int bytes = sqlite3_column_bytes(stmt, column);
  return text == nullptr ? std::string{} : std::string(text, static_cast<std::size_t>(bytes));
}

/// A stored REAL (NULL stands for NaN).
double column_number(sqlite3_stmt* stmt, int column) {
  if (sqlite3_column_type(stmt, column) == SQLITE_NULL) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return sqlite3_column_double(stmt, column);
}

}  // namespace

struct ResultStore::Impl {
  std::filesystem::path file;
  StoreMeta meta;
  sqlite3* db = nullptr;
  Statement begin, commit, insert, select_rows, select_trials, count_rows;
  std::size_t uncommitted = 0;

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() {
    // Statements must be finalized before the connection closes.
    begin = {};
    commit = {};
    insert = {};
    select_rows = {};
    select_trials = {};
    count_rows = {};
    sqlite3_close(db);
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(file.string() + ": " + what + ": " + sqlite3_errmsg(db));
  }

  void exec(const std::string& sql) {
    char* error = nullptr;
    if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
      const std::string message = error != nullptr ? error : "unknown error";
      sqlite3_free(error);
      throw std::runtime_error(file.string() + ": " + sql.substr(0, 40) + ": " + message);
    }
  }

  void step_done(sqlite3_stmt* stmt, const std::string& what) {
    ResetOnExit reset(stmt);
    if (sqlite3_step(stmt) != SQLITE_DONE) fail(what);
  }

  /// Opens the connection, enters exclusive WAL mode and takes the lock at once.
  void connect(bool create) {
    const int flags = SQLITE_OPEN_READWRITE | (create ? SQLITE_OPEN_CREATE : 0) |
                      SQLITE_OPEN_NOMUTEX;
    if (sqlite3_open_v2(file.c_str(), &db, flags, nullptr) != SQLITE_OK) {
      throw InputError(file.string() + ": cannot " + (create ? "create" : "open") +
                       " the result store: " + sqlite3_errmsg(db));
    }
    sqlite3_extended_result_codes(db, 1);
    // EXCLUSIVE before WAL: the WAL index then lives in heap memory, not in a -shm file.
    exec("PRAGMA locking_mode=EXCLUSIVE");
    char* error = nullptr;
    if (sqlite3_exec(db, "BEGIN EXCLUSIVE; COMMIT;", nullptr, nullptr, &error) != SQLITE_OK) {
      const std::string message = error != nullptr ? error : "unknown error";
      sqlite3_free(error);
      if (message.find("not a database") != std::string::npos) {
        throw InputError(file.string() + ": not a griplab result store (" + message + ")");
      }
      throw InputError(file.string() + ": " + message +
                       " (is another griplab process using this run directory?)");
    }
    exec("PRAGMA journal_mode=WAL");
    exec("PRAGMA synchronous=NORMAL");
  }

  /// The trials with every parameter under its dotted name and the seed as text (SQLite
  /// integers are signed: a seed >= 2^63 is stored as its two's complement), for queries by
  /// hand: SELECT "object.mu", outcome FROM trials_named.
  std::string named_view_sql() const {
    std::string sql = "CREATE VIEW trials_named AS SELECT trial, grp AS \"group\", "
                      "CASE WHEN seed < 0 THEN printf('%llu', seed) ELSE CAST(seed AS TEXT) END "
                      "AS seed, object, policy, outcome, slipped, damaged, peak_grip_N, "
                      "final_grip_N, peak_contact_N, slip_mm, lift_mm, sim_s, wall_s, invalid_reason";
    for (std::size_t i = 0; i < meta.parameter_keys.size(); ++i) {
      sql += ", " + parameter_column(i) + " AS " + quoted_identifier(meta.parameter_keys[i]);
    }
    for (std::size_t i = 0; i < meta.measure_keys.size(); ++i) {
      sql += ", " + measure_column(i) + " AS " + quoted_identifier(meta.measure_keys[i]);
    }
    return sql + " FROM trials";
  }

  void create_schema() {
    std::string trials = "CREATE TABLE trials(trial INTEGER PRIMARY KEY, grp INTEGER, "
                         "seed INTEGER, object TEXT, policy TEXT, outcome TEXT NOT NULL, "
                         "slipped INTEGER NOT NULL, damaged INTEGER NOT NULL";
    // Metric and parameter columns have no declared type (no affinity): SQLite keeps each
    // value exactly as bound, REAL as REAL (including -0.0) and TEXT as TEXT.
    for (const char* metric :
         {"peak_grip_N", "final_grip_N", "peak_contact_N", "slip_mm", "lift_mm", "sim_s", "wall_s"}) {
      trials.append(", ").append(metric);
    }
    trials += ", invalid_reason TEXT NOT NULL";
    for (std::size_t i = 0; i < meta.parameter_keys.size(); ++i) {
      trials += ", " + parameter_column(i);
    }
    for (std::size_t i = 0; i < meta.measure_keys.size(); ++i) trials += ", " + measure_column(i);
    trials += ")";
    exec("BEGIN");
    exec("CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL)");
    exec(trials);
    exec(named_view_sql());
    Statement put(db, "INSERT INTO meta(key, value) VALUES(?, ?)");
    const std::pair<std::string_view, std::string> rows[] = {
        {"format", std::string(kFormat)},
        {"experiment", meta.experiment},
        {"master_seed", std::to_string(meta.master_seed)},
        {"trial_count", std::to_string(meta.trial_count)},
        {"parameter_keys", json_list(meta.parameter_keys)},
        {"swept_keys", json_list(meta.swept_keys)},
        {"measure_keys", json_list(meta.measure_keys)},
        {"experiment_text", meta.experiment_text},
        {"shard_index", std::to_string(meta.shard_index)},
        {"shard_count", std::to_string(meta.shard_count)},
    };
    for (const auto& [key, value] : rows) {
      bind_text(put.get(), 1, key);
      bind_text(put.get(), 2, value);
      step_done(put.get(), "write meta");
    }
    exec("COMMIT");
  }

  void read_meta() {
    const auto not_a_store = [&](const std::string& why) {
      return InputError(file.string() + ": not a griplab result store (" + why + ")");
    };
    sqlite3_stmt* raw = nullptr;
    if (sqlite3_prepare_v2(db, "SELECT key, value FROM meta", -1, &raw, nullptr) != SQLITE_OK) {
      sqlite3_finalize(raw);
      throw not_a_store(sqlite3_errmsg(db));
    }
    std::vector<std::pair<std::string, std::string>> rows;
    while (sqlite3_step(raw) == SQLITE_ROW) rows.emplace_back(column_text(raw, 0), column_text(raw, 1));
    sqlite3_finalize(raw);
    const auto value = [&](std::string_view key) -> const std::string& {
      for (const auto& [k, v] : rows) {
        if (k == key) return v;
      }
      throw not_a_store("meta has no \"" + std::string(key) + "\"");
    };
    if (value("format") != kFormat) {
      throw not_a_store("format \"" + value("format") + "\", expected \"" + std::string(kFormat) + "\"");
    }
    try {
      meta.experiment = value("experiment");
      meta.master_seed = std::stoull(value("master_seed"));
      meta.trial_count = std::stoull(value("trial_count"));
      meta.parameter_keys = parse_json_list(value("parameter_keys"));
      meta.swept_keys = parse_json_list(value("swept_keys"));
      // Stores written before measures existed have none.
      const bool has_measures = std::any_of(rows.begin(), rows.end(),
                                            [](const auto& r) { return r.first == "measure_keys"; });
      if (has_measures) meta.measure_keys = parse_json_list(value("measure_keys"));
      meta.experiment_text = value("experiment_text");
      meta.shard_index = std::stoull(value("shard_index"));
      meta.shard_count = std::stoull(value("shard_count"));
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& error) {
      throw not_a_store(std::string("unreadable meta: ") + error.what());
    }
  }

  void prepare_statements() {
    begin = Statement(db, "BEGIN");
    commit = Statement(db, "COMMIT");
    std::string columns(kFixedColumns);
    std::string placeholders = "?";
    for (int i = 1; i < kFixedColumnCount; ++i) placeholders += ", ?";
    for (std::size_t i = 0; i < meta.parameter_keys.size(); ++i) {
      columns += ", " + parameter_column(i);
      placeholders += ", ?";
    }
    for (std::size_t i = 0; i < meta.measure_keys.size(); ++i) {
      columns += ", " + measure_column(i);
      placeholders += ", ?";
    }
    insert = Statement(db, "INSERT INTO trials(" + columns + ") VALUES(" + placeholders + ")");
    select_rows = Statement(db, "SELECT " + columns + " FROM trials ORDER BY trial");
    select_trials = Statement(db, "SELECT trial FROM trials ORDER BY trial");
    count_rows = Statement(db, "SELECT count(*) FROM trials");
  }

  void check_parameters(const TrialRow& row) const {
    const auto& keys = meta.parameter_keys;
    if (row.group == kUnknownGroup && row.parameters.empty()) return;
    bool same = row.parameters.size() == keys.size();
    for (std::size_t i = 0; same && i < keys.size(); ++i) same = row.parameters[i].key == keys[i];
    if (!same) {
      std::string got;
      for (const auto& p : row.parameters) got += (got.empty() ? "" : ", ") + p.key;
      throw std::invalid_argument("trial " + std::to_string(row.trial) + ": parameters [" + got +
                                  "] differ from the experiment's keys " + json_list(keys));
    }
    if (!row.metrics.measures.empty() && row.metrics.measures.size() != meta.measure_keys.size()) {
      throw std::invalid_argument("trial " + std::to_string(row.trial) + ": " +
                                  std::to_string(row.metrics.measures.size()) +
                                  " measures for the experiment's keys " + json_list(meta.measure_keys));
    }
  }

  void bind_row(sqlite3_stmt* s, const TrialRow& row) {
    const bool known = row.group != kUnknownGroup;
    const engine::TrialMetrics& m = row.metrics;
    sqlite3_bind_int64(s, 1, to_sql_int(row.trial));
    if (known) {
      sqlite3_bind_int64(s, 2, to_sql_int(row.group));
      sqlite3_bind_int64(s, 3, to_sql_int(row.seed));
      bind_text(s, 4, row.object);
      bind_text(s, 5, row.policy);
    }  // else: unbound parameters are NULL
    bind_text(s, 6, engine::to_string(row.outcome));
    sqlite3_bind_int(s, 7, m.slipped ? 1 : 0);
    sqlite3_bind_int(s, 8, m.damaged ? 1 : 0);
    int column = 9;
    for (const double value : {m.peak_grip_N, m.final_grip_N, m.peak_contact_N, m.slip_mm,
                               m.lift_mm, m.sim_s, row.wall_s}) {
      sqlite3_bind_double(s, column++, value);  // NaN binds as NULL
    }
    bind_text(s, column++, m.invalid_reason);
    for (const ParameterValue& p : row.parameters) {
      if (p.is_text) {
        bind_text(s, column, p.text);
      } else {
        sqlite3_bind_double(s, column, p.number);
      }
      ++column;
    }
    for (const double value : m.measures) sqlite3_bind_double(s, column++, value);  // NaN: NULL
  }

  void read_row(sqlite3_stmt* s, TrialRow& row) const {
    engine::TrialMetrics& m = row.metrics;
    row.trial = from_sql_int(sqlite3_column_int64(s, 0));
    const bool known = sqlite3_column_type(s, 1) != SQLITE_NULL;
    row.group = known ? from_sql_int(sqlite3_column_int64(s, 1)) : kUnknownGroup;
    row.seed = known ? from_sql_int(sqlite3_column_int64(s, 2)) : 0;
    row.object = column_text(s, 3);
    row.policy = column_text(s, 4);
    const std::string outcome = column_text(s, 5);
    const auto parsed = engine::outcome_from_string(outcome);
    if (!parsed) {
      throw std::runtime_error(file.string() + ": trial " + std::to_string(row.trial) +
                               " has unknown outcome \"" + outcome + "\"");
    }
    row.outcome = *parsed;
    row.metrics.no_grasp = row.outcome == engine::Outcome::no_grasp;
    m.slipped = sqlite3_column_int(s, 6) != 0;
    m.damaged = sqlite3_column_int(s, 7) != 0;
    m.peak_grip_N = column_number(s, 8);
    m.final_grip_N = column_number(s, 9);
    m.peak_contact_N = column_number(s, 10);
    m.slip_mm = column_number(s, 11);
    m.lift_mm = column_number(s, 12);
    m.sim_s = column_number(s, 13);
    row.wall_s = column_number(s, 14);
    m.invalid_reason = column_text(s, 15);
    row.parameters.resize(meta.parameter_keys.size());
    for (std::size_t i = 0; i < row.parameters.size(); ++i) {
      const int column = kFixedColumnCount + static_cast<int>(i);
      ParameterValue& p = row.parameters[i];
      p.key = meta.parameter_keys[i];
      p.is_text = sqlite3_column_type(s, column) == SQLITE_TEXT;
      p.number = p.is_text ? 0.0 : column_number(s, column);
      p.text = p.is_text ? column_text(s, column) : std::string{};
    }
    m.measures.resize(meta.measure_keys.size());
    for (std::size_t i = 0; i < m.measures.size(); ++i) {
      m.measures[i] = column_number(s, kFixedColumnCount + static_cast<int>(row.parameters.size() + i));
    }
  }
};

std::string experiment_mismatch(const StoreMeta& stored, const StoreMeta& wanted) {
  std::string out;
  const auto differs = [&](std::string_view field, const std::string& a, const std::string& b) {
    if (a == b) return;
    if (!out.empty()) out += "; ";
    out.append(field).append(": stored ").append(a).append(", wanted ").append(b);
  };
  differs("experiment", "\"" + stored.experiment + "\"", "\"" + wanted.experiment + "\"");
  differs("master seed", std::to_string(stored.master_seed), std::to_string(wanted.master_seed));
  differs("trial count", std::to_string(stored.trial_count), std::to_string(wanted.trial_count));
  differs("parameter keys", json_list(stored.parameter_keys), json_list(wanted.parameter_keys));
  differs("swept keys", json_list(stored.swept_keys), json_list(wanted.swept_keys));
  differs("measure keys", json_list(stored.measure_keys), json_list(wanted.measure_keys));
  if (stored.experiment_text != wanted.experiment_text) {
    if (!out.empty()) out += "; ";
    out += "resolved experiment text differs";
  }
  return out;
}

ResultStore::ResultStore(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ResultStore::ResultStore(ResultStore&&) noexcept = default;
ResultStore& ResultStore::operator=(ResultStore&&) noexcept = default;

ResultStore::~ResultStore() {
  if (impl_ == nullptr) return;
  try {
    commit();
  } catch (...) {
    // A destructor must not throw; the rows stay uncommitted, as after a kill.
  }
}

ResultStore ResultStore::create(const std::filesystem::path& file, const StoreMeta& meta) {
  std::error_code error;
  if (std::filesystem::exists(file, error)) {
    throw InputError(file.string() + ": a result store already exists");
  }
  auto impl = std::make_unique<Impl>();
  impl->file = file;
  impl->meta = meta;
  impl->connect(/*create=*/true);
  impl->create_schema();
  impl->prepare_statements();
  return ResultStore(std::move(impl));
}

ResultStore ResultStore::open(const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    throw InputError(file.string() + ": no result store there");
  }
  auto impl = std::make_unique<Impl>();
  impl->file = file;
  impl->connect(/*create=*/false);
  impl->read_meta();
  try {
    impl->prepare_statements();  // fails on a missing or altered trials table
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(file.string() + ": not a griplab result store (" + e.what() + ")");
  }
  return ResultStore(std::move(impl));
}

const StoreMeta& ResultStore::meta() const { return impl_->meta; }
const std::filesystem::path& ResultStore::file() const { return impl_->file; }
std::size_t ResultStore::uncommitted() const { return impl_->uncommitted; }

void ResultStore::insert(const TrialRow& row) {
  Impl& s = *impl_;
  s.check_parameters(row);
  if (sqlite3_get_autocommit(s.db) != 0) {
    s.step_done(s.begin.get(), "begin transaction");
  }
  sqlite3_stmt* stmt = s.insert.get();
  ResetOnExit reset(stmt);
  s.bind_row(stmt, row);
  const int rc = sqlite3_step(stmt);
  if (rc == SQLITE_CONSTRAINT_PRIMARYKEY) {
    throw DuplicateTrialError(s.file.string() + ": trial " + std::to_string(row.trial) +
                              " is already stored");
  }
  if (rc != SQLITE_DONE) s.fail("insert trial " + std::to_string(row.trial));
  ++s.uncommitted;
}

void ResultStore::commit() {
  Impl& s = *impl_;
  if (sqlite3_get_autocommit(s.db) != 0) return;  // no open transaction
  s.step_done(s.commit.get(), "commit");
  s.uncommitted = 0;
}

std::uint64_t ResultStore::row_count() const {
  sqlite3_stmt* stmt = impl_->count_rows.get();
  ResetOnExit reset(stmt);
  if (sqlite3_step(stmt) != SQLITE_ROW) impl_->fail("count trials");
  return from_sql_int(sqlite3_column_int64(stmt, 0));
}

void ResultStore::for_each_finished_trial(const std::function<void(std::uint64_t)>& visit) const {
  sqlite3_stmt* stmt = impl_->select_trials.get();
  ResetOnExit reset(stmt);
  int rc = SQLITE_ROW;
  while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) visit(from_sql_int(sqlite3_column_int64(stmt, 0)));
  if (rc != SQLITE_DONE) impl_->fail("read trial indices");
}

std::vector<std::uint64_t> ResultStore::finished_trials() const {
  std::vector<std::uint64_t> trials;
  for_each_finished_trial([&](std::uint64_t trial) { trials.push_back(trial); });
  return trials;
}

void ResultStore::for_each_row(const std::function<void(const TrialRow&)>& visit) const {
  sqlite3_stmt* stmt = impl_->select_rows.get();
  ResetOnExit reset(stmt);
  TrialRow row;  // reused: its strings keep their capacity from row to row
  int rc = SQLITE_ROW;
  while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) {
    impl_->read_row(stmt, row);
    visit(row);
  }
  if (rc != SQLITE_DONE) impl_->fail("read trials");
}

}  // namespace griplab::experiments
