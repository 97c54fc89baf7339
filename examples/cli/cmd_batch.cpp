// gaitkin batch MANIFEST.csv|FOLDER --out results.sqlite [--jobs N] [--shard I/N] [pipeline
// options]: every trial of an archive through the same pipeline (markers, Plug-in-Gait, optional
// kinetics, events, cycles, spatiotemporal parameters) into one SQLite database, resumable and
// failure-isolated; `gaitkin batch merge SHARD.sqlite... --out results.sqlite` combines shards.
// The schema, the folder rule and the queries are docs/batch.md.
#include <unistd.h>

#include <csignal>
#include <cstdlib>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <deque>
#include <exception>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "gaitkin/io/detail/file.hpp"
#include "gaitkin/io/detail/text.hpp"
#include "gaitkin/io/force_plates.hpp"
#include "gaitkin/io/norms.hpp"
#include "gaitkin/io/trial_io.hpp"
#include "gaitkin/pig.hpp"
#include "gaitkin/signal/cycles.hpp"
#include "gaitkin/signal/events.hpp"
#include "gaitkin/version.hpp"
#include "sqlite.hpp"

namespace gaitkin::cli {
namespace {

namespace fs = std::filesystem;

/// The schema this gaitkin writes (docs/batch.md); a database of another version is refused.
constexpr int kSchemaVersion = 1;

const char* const kSchema = R"SQL(
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS trials (
  trial_id INTEGER PRIMARY KEY,
  path TEXT NOT NULL UNIQUE,
  content_hash TEXT NOT NULL,
  options_hash TEXT NOT NULL,
  options TEXT NOT NULL,
  subject TEXT,
  static TEXT,
  visit TEXT,
  condition TEXT,
  attributes TEXT NOT NULL,
  status TEXT NOT NULL CHECK (status IN ('ok', 'failed')),
  error TEXT,
  warnings TEXT,
  gaitkin_version TEXT NOT NULL,
  frames INTEGER,
  rate REAL,
  first_frame INTEGER,
  events_source TEXT,
  processed_at TEXT NOT NULL,
  seconds REAL
);
CREATE INDEX IF NOT EXISTS trials_visit_condition ON trials (visit, condition);
CREATE TABLE IF NOT EXISTS events (
  trial_id INTEGER NOT NULL REFERENCES trials (trial_id) ON DELETE CASCADE,
  side TEXT NOT NULL,
  type TEXT NOT NULL,
  frame REAL NOT NULL,
  source TEXT NOT NULL
);
CREATE INDEX IF NOT EXISTS events_trial ON events (trial_id);
CREATE TABLE IF NOT EXISTS cycles (
  trial_id INTEGER NOT NULL REFERENCES trials (trial_id) ON DELETE CASCADE,
  side TEXT NOT NULL,
  cycle INTEGER NOT NULL,
  variable TEXT NOT NULL,
  percent REAL NOT NULL,
  value REAL
);
CREATE INDEX IF NOT EXISTS cycles_trial ON cycles (trial_id);
CREATE TABLE IF NOT EXISTS spatiotemporal (
  trial_id INTEGER NOT NULL REFERENCES trials (trial_id) ON DELETE CASCADE,
  side TEXT NOT NULL,
  cycle INTEGER,
  parameter TEXT NOT NULL,
  value REAL
);
CREATE INDEX IF NOT EXISTS spatiotemporal_trial ON spatiotemporal (trial_id);
CREATE TABLE IF NOT EXISTS scores (
  trial_id INTEGER NOT NULL REFERENCES trials (trial_id) ON DELETE CASCADE,
  side TEXT NOT NULL,
  score TEXT NOT NULL CHECK (score IN ('GVS', 'GPS')),
  variable TEXT,
  value REAL
);
CREATE INDEX IF NOT EXISTS scores_trial ON scores (trial_id);
)SQL";

// ---- the database ------------------------------------------------------------------------------

// Opens `path` for writing: WAL journal (a kill at any moment leaves the committed trials and
// nothing else), foreign-key checks off (the writer deletes a trial's rows itself), the schema
// created or its version checked. A new database gets 32 KiB pages: a trial's 5,454 cycle rows
// are then about 10 page writes instead of 75 (docs/performance.md, "Batch processing"); an
// existing one keeps its page size. The WAL is checkpointed every 64 MiB.
std::unique_ptr<SqliteDatabase> open_results(const std::string& path) {
  auto db = std::make_unique<SqliteDatabase>(path, true);
  db->exec(
      "PRAGMA page_size = 32768; PRAGMA journal_mode = WAL; PRAGMA synchronous = NORMAL; "
      "PRAGMA foreign_keys = OFF; PRAGMA cache_size = -65536; PRAGMA wal_autocheckpoint = 2048;");
  db->exec("BEGIN IMMEDIATE");
  db->exec(kSchema);
  SqliteStatement get = db->prepare("SELECT value FROM meta WHERE key = 'schema_version'");
  if (get.step()) {
    const std::string v = get.text(0);
    if (v != std::to_string(kSchemaVersion)) {
      db->exec("ROLLBACK");
      throw InvalidArgument("'" + path + "' has schema version " + v + "; this gaitkin (" +
                            version_string() + ") writes version " +
                            std::to_string(kSchemaVersion) +
                            ": use a new --out, or the gaitkin that made it");
    }
  } else {
    SqliteStatement put = db->prepare("INSERT INTO meta (key, value) VALUES (?, ?)");
    put.bind(1, "schema_version").bind(2, std::to_string(kSchemaVersion)).run();
    put.bind(1, "created_by").bind(2, std::string("gaitkin ") + version_string()).run();
  }
  get.reset();
  db->exec("COMMIT");
  return db;
}

// ---- the manifest ----------------------------------------------------------------------------

bool is_c3d(const fs::path& p) {
  return gaitkin::detail::ascii_lower(p.extension().string()) == ".c3d";
}

// The folder rule (docs/batch.md): in every folder under `root` holding .c3d files, the one
// whose name contains "static" (any case) is the static trial and the one .vsk the subject;
// every other .c3d is a trial, its visit the folder's path under `root`. A folder with two
// static trials or two .vsk files is an error naming it.
std::vector<ManifestRow> scan_folder(const std::string& root) {
  std::map<fs::path, std::vector<fs::path>> by_folder;
  for (const fs::directory_entry& e :
       fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied))
    if (e.is_regular_file()) by_folder[e.path().parent_path()].push_back(e.path());
  std::vector<ManifestRow> rows;
  for (auto& [folder, files] : by_folder) {
    std::sort(files.begin(), files.end());
    std::vector<fs::path> statics, vsks, trials;
    for (const fs::path& f : files) {
      const std::string name = gaitkin::detail::ascii_lower(f.filename().string());
      if (gaitkin::detail::ascii_lower(f.extension().string()) == ".vsk")
        vsks.push_back(f);
      else if (is_c3d(f))
        (name.find("static") != std::string::npos ? statics : trials).push_back(f);
    }
    if (trials.empty()) continue;
    if (statics.size() > 1 || vsks.size() > 1)
      throw InvalidArgument("'" + folder.string() + "' holds " + std::to_string(statics.size()) +
                            " static trials and " + std::to_string(vsks.size()) +
                            " .vsk files: the folder rule needs at most one of each (write a "
                            "manifest instead)");
    const std::string visit = fs::relative(folder, root).lexically_normal().string();
    for (const fs::path& t : trials) {
      ManifestRow r;
      r.trial = resolve_path(t.string(), {});
      r.subject = vsks.empty() ? std::string() : resolve_path(vsks[0].string(), {});
      r.static_path = statics.empty() ? std::string() : resolve_path(statics[0].string(), {});
      r.visit = visit == "." ? std::string() : visit;
      r.source = "folder " + folder.string();
      rows.push_back(std::move(r));
    }
  }
  return rows;
}

// ---- hashes ------------------------------------------------------------------------------------

// FNV-1a, 64 bits, over 8-byte little-endian words (the last partial word byte by byte): the
// identity of a trial's inputs, eight times faster than byte by byte on a 2 MB trial (not a
// security hash; docs/batch.md).
struct Fnv1a {
  static constexpr std::uint64_t kPrime = 1099511628211ull;
  std::uint64_t h = 14695981039346656037ull;
  void add(const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
      std::uint64_t w = 0;
      for (int k = 7; k >= 0; --k) w = (w << 8) | b[i + static_cast<std::size_t>(k)];
      h = (h ^ w) * kPrime;
    }
    for (; i < n; ++i) h = (h ^ b[i]) * kPrime;
  }
  // Bulk content (a trial's 2 MB): four FNV-1a lanes over interleaved 8-byte words (word k
  // to lane k mod 4), folded into the hash in lane order, then the tail as add() takes it.
  // The lanes do not wait on each other's multiply: about three times faster than one lane.
  void add_bulk(const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    std::uint64_t lane[4] = {h, h ^ 1, h ^ 2, h ^ 3};
    std::size_t i = 0;
    for (; i + 32 <= n; i += 32)
      for (std::size_t k = 0; k < 4; ++k) {
        std::uint64_t w = 0;
        for (int j = 7; j >= 0; --j) w = (w << 8) | b[i + 8 * k + static_cast<std::size_t>(j)];
        lane[k] = (lane[k] ^ w) * kPrime;
      }
    for (std::uint64_t l : lane) h = (h ^ l) * kPrime;
    add(b + i, n - i);
  }
  void add(const std::string& s) {
    add(s.data(), s.size());
    const char zero = 0;
    add(&zero, 1);
  }
  std::string hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
  }
};

// The hash of the trial's, the subject file's and the static trial's contents; the trial's
// bytes are left in `trial_bytes` for the pipeline, which parses them instead of reading the
// file a second time.
std::string content_hash(const ManifestRow& r, std::vector<std::uint8_t>& trial_bytes) {
  Fnv1a f;
  std::vector<std::uint8_t> other;
  for (const std::string* p : {&r.trial, &r.subject, &r.static_path}) {
    if (p->empty()) {
      f.add(std::string("-"));
      continue;
    }
    std::vector<std::uint8_t>& bytes = p == &r.trial ? trial_bytes : other;
    io::detail::read_file_bytes(*p, bytes);
    f.add_bulk(bytes.data(), bytes.size());
    f.add(std::to_string(bytes.size()));
  }
  return f.hex();
}

// ---- the pipeline ------------------------------------------------------------------------------

struct BatchOptions {
  std::string input, out, shard, up, body = "lower", norms;
  std::string method = "pig", smooth;       // --method pig|gom, --smooth (gom)
  std::shared_ptr<const Norms> norms_data;  // --norms, read once
  std::string norms_hash;                   // of the norms file's content
  int jobs = 0;
  bool kinetics = false;
  long fill_gaps = 0;
  double cutoff_hz = 0;
  int order = 2;
  long points = 101;
  std::size_t shard_index = 0, shard_count = 1;  // 0-based index of --shard I/N
};

// The options that change a trial's results, as canonical JSON: a trial is redone when they do.
std::string options_json(const BatchOptions& o) {
  nlohmann::ordered_json j;
  if (o.method != "pig") {  // pig databases keep the hash they had before --method
    j["method"] = o.method;
    if (!o.smooth.empty()) j["smooth"] = o.smooth;
  }
  j["body"] = o.body;
  j["kinetics"] = o.kinetics;
  j["fill_gaps"] = o.fill_gaps;
  j["cutoff_hz"] = o.cutoff_hz;
  j["order"] = o.order;
  j["points"] = o.points;
  j["up"] = o.up;
  j["events"] = "stored, else detected from the markers";
  j["norms"] = o.norms.empty() ? nlohmann::ordered_json(nullptr)
                               : nlohmann::ordered_json(o.norms + " " + o.norms_hash);
  j["gaitkin"] = version_string();
  return j.dump();
}

struct TrialResult {
  ManifestRow row;
  std::string hash;
  bool skipped = false, ok = false;
  std::string error;
  std::vector<std::string> warnings;
  std::size_t frames = 0;
  double rate = 0;
  int first_frame = 1;
  std::string events_source;
  std::vector<GaitEvent> events;
  std::vector<std::string> variables;
  std::array<SideCycles, 2> cycles;
  Spatiotemporal spatiotemporal;
  std::optional<GaitProfile> scores;  // with --norms
  double seconds = 0;
};

// The columns a batch cuts into cycles: the angles, and the kinetics when computed.
std::vector<std::size_t> cycle_columns(const Table& t) {
  std::vector<std::size_t> out;
  for (std::size_t c = 0; c < t.column_count(); ++c) {
    const std::string& n = t.names[c];
    if (n.find("Angle") != std::string::npos || n.find("Moment") != std::string::npos ||
        n.find("Power") != std::string::npos || n.find("Force") != std::string::npos)
      out.push_back(c);
  }
  return out;
}

// The trial from the bytes content_hash() read: a C3D without its analog samples unless
// kinetics need them, and without the model outputs a Nexus file stores (the batch computes
// its own): about a third of Movement_trial's samples (docs/performance.md, "Batch").
Trial read_batch_trial(const BatchOptions& o, const std::string& path,
                       const std::vector<std::uint8_t>& bytes) {
  if (io::format_from_path(path) != io::TrialFormat::C3d) return read_input(path, true);
  io::C3dReadOptions ro;
  ro.analog = o.kinetics;
  ro.model_outputs = false;
  return io::read_c3d_bytes(bytes.data(), bytes.size(), path, ro);
}

void run_pipeline(const BatchOptions& o, TrialResult& r, const std::vector<std::uint8_t>& bytes) {
  Trial trial = read_batch_trial(o, r.row.trial, bytes);
  r.warnings = trial.warnings;
  r.frames = trial.frame_count();
  r.rate = trial.rate;
  r.first_frame = trial.first_frame;
  MarkerSteps steps;
  steps.fill_gaps = o.fill_gaps;
  steps.cutoff_hz = o.cutoff_hz;
  steps.order = o.order;
  process_markers(trial, steps, nullptr);
  PigOfTrialOptions po;
  po.subject = r.row.subject;
  po.static_path = r.row.static_path;
  po.up = o.up;
  po.body = o.body == "full" ? PigBody::Full : PigBody::Lower;
  po.kinetics = o.kinetics;
  PigTrialResult pig;
  if (o.method == "gom") {
    // The Plug-in-Gait lower body by global optimisation, calibrated on the row's static trial
    // (as `gaitkin angles --method gom [--smooth]`; a row without one fails).
    AnglesOptions a = angles_options_of(r.row.trial, po);
    a.method = "gom";
    a.smooth = o.smooth;
    if (a.static_path.empty())
      throw InvalidArgument("--method gom needs the row's static trial (the static column)");
    GomPigAngles g = gom_pig_angles(a, trial);
    pig.table = std::move(g.table);
    if (g.unsolved_frames)
      r.warnings.push_back(std::to_string(g.unsolved_frames) +
                           " frames unsolved (too few markers): NaN");
  } else {
    pig = pig_of_trial(r.row.trial, trial, po, &r.warnings);
  }
  // Events as `gaitkin cycles` takes them: stored, else detected from the markers.
  EventDetectionOptions detection;
  detection.up = stated_up(o.up);
  TrialEvents ev = trial_gait_events(trial, detection);
  r.events = std::move(ev.events);
  r.events_source = ev.detected ? "detected" : "stored";
  const std::vector<std::size_t> cols = cycle_columns(pig.table);
  for (std::size_t c : cols) r.variables.push_back(pig.table.names[c]);
  r.cycles =
      cut_cycles(pig.table, cols, trial.first_frame, r.events, static_cast<std::size_t>(o.points));
  r.spatiotemporal = spatiotemporal(trial, r.events, detection);
  if (o.norms_data)
    r.scores = trial_gait_profile(pig.table, trial.first_frame, r.events, *o.norms_data);
}

// ---- writing a trial ---------------------------------------------------------------------------

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string attributes_json(const ManifestRow& r) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [k, v] : r.attributes) j[k] = v;
  return j.dump();
}

// Deletes a trial's rows by path from database `schema` ("main"): the child tables' first (the
// writer's connection does not enforce the foreign keys, whose checks cost a fifth of the write
// time; a user's connection may), then the trial's.
class TrialDeleter {
 public:
  TrialDeleter(SqliteDatabase& db, const std::string& schema) {
    const std::string in =
        " WHERE trial_id IN (SELECT trial_id FROM " + schema + ".trials WHERE path = ?)";
    for (const char* t : {"events", "cycles", "spatiotemporal", "scores"})
      children_.push_back(db.prepare("DELETE FROM " + schema + "." + t + in));
    trial_ = db.prepare("DELETE FROM " + schema + ".trials WHERE path = ?");
  }
  void run(const std::string& path) {
    for (SqliteStatement& c : children_) c.bind(1, path).run();
    trial_.bind(1, path).run();
  }

 private:
  std::vector<SqliteStatement> children_;
  SqliteStatement trial_;
};

class ResultWriter {
 public:
  ResultWriter(SqliteDatabase& db, std::string options, std::string options_hash,
               std::size_t points)
      : db_(db),
        options_(std::move(options)),
        options_hash_(std::move(options_hash)),
        del_(db, "main"),
        trial_(db.prepare(
            "INSERT INTO trials (path, content_hash, options_hash, options, subject, static, "
            "visit, condition, attributes, status, error, warnings, gaitkin_version, frames, "
            "rate, first_frame, events_source, processed_at, seconds) VALUES (?, ?, ?, ?, ?, ?, "
            "?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")),
        event_(db.prepare(
            "INSERT INTO events (trial_id, side, type, frame, source) VALUES (?, ?, ?, ?, ?)")),
        cycle_(db.prepare(curve_insert(points))),
        st_(db.prepare("INSERT INTO spatiotemporal (trial_id, side, cycle, parameter, value) "
                       "VALUES (?, ?, ?, ?, ?)")),
        score_(db.prepare("INSERT INTO scores (trial_id, side, score, variable, value) VALUES "
                          "(?, ?, ?, ?, ?)")) {}

  // One transaction: the trial's old rows (cascading to its events, cycles, parameters) out,
  // the new ones in.
  void write(const TrialResult& r, std::size_t points) {
    db_.exec("BEGIN IMMEDIATE");
    try {
      del_.run(r.row.trial);  // the trial's rows, if any: a redo replaces them
      trial_.bind(1, r.row.trial).bind(2, r.hash).bind(3, options_hash_).bind(4, options_);
      r.row.subject.empty() ? trial_.bind_null(5) : trial_.bind(5, r.row.subject);
      r.row.static_path.empty() ? trial_.bind_null(6) : trial_.bind(6, r.row.static_path);
      trial_.bind(7, r.row.visit).bind(8, r.row.condition).bind(9, attributes_json(r.row));
      trial_.bind(10, r.ok ? "ok" : "failed");
      r.ok ? trial_.bind_null(11) : trial_.bind(11, r.error);
      trial_.bind(12, nlohmann::json(r.warnings).dump()).bind(13, version_string());
      if (r.ok) {
        trial_.bind(14, r.frames).bind(15, r.rate).bind(16, r.first_frame);
        trial_.bind(17, r.events_source);
      } else {
        for (int k = 14; k <= 17; ++k) trial_.bind_null(k);
      }
      trial_.bind(18, utc_now()).bind(19, r.seconds);
      trial_.run();
      const std::int64_t id = db_.last_insert_rowid();
      if (r.ok) write_results(id, r, points);
      db_.exec("COMMIT");
    } catch (...) {
      db_.exec("ROLLBACK");
      throw;
    }
  }

 private:
  void write_results(std::int64_t id, const TrialResult& r, std::size_t points) {
    for (const GaitEvent& e : r.events) {
      event_.bind(1, id).bind(2, side_name(e.side)).bind(3, event_label(e.type));
      event_.bind(4, e.frame).bind(5, event_source_name(e.source)).run();
    }
    const std::vector<double> percent = linspace(0, 100, points);
    for (int s = 0; s < 2; ++s) {
      const SideCycles& side = r.cycles[static_cast<std::size_t>(s)];
      static const std::string kSide[2] = {"Left", "Right"};
      const std::string& name = kSide[s];
      const ColumnSide mine = s == 0 ? ColumnSide::Left : ColumnSide::Right;
      for (std::size_t n = 0; n < side.curves.size(); ++n)
        for (std::size_t v = 0; v < r.variables.size(); ++v) {
          const ColumnSide cs = column_side(r.variables[v]);
          if (cs != mine && cs != ColumnSide::Both) continue;  // the other side's column
          // One statement per curve: its points as rows of one INSERT (a third of the time
          // of one INSERT per row).
          int i = 1;
          for (std::size_t k = 0; k < points; ++k) {
            cycle_.bind(i, id).bind_static(i + 1, name).bind(i + 2, n + 1);
            cycle_.bind_static(i + 3, r.variables[v]).bind(i + 4, percent[k]);
            cycle_.bind(i + 5, side.curves[n][v][k]);
            i += 6;
          }
          cycle_.run();
        }
      const SpatiotemporalSide& st = s == 0 ? r.spatiotemporal.left : r.spatiotemporal.right;
      for (std::size_t n = 0; n <= st.cycles.size(); ++n) {
        const SpatiotemporalCycle& c = n < st.cycles.size() ? st.cycles[n] : st.mean;
        for (const auto& [param, member] : spatiotemporal_parameters()) {
          st_.bind(1, id).bind(2, name);
          n < st.cycles.size() ? st_.bind(3, n + 1) : st_.bind_null(3);  // NULL: the mean
          st_.bind(4, param).bind(5, c.*member).run();
        }
      }
    }
    if (r.scores) {
      const GaitProfile& p = *r.scores;
      for (int s = 0; s < 2; ++s) {
        const char* side = s == 0 ? "Left" : "Right";
        for (std::size_t v = 0; v < kGpsVariableCount; ++v)
          score_.bind(1, id)
              .bind(2, side)
              .bind(3, "GVS")
              .bind(4, kGpsVariables[v])
              .bind(5, p.gvs[static_cast<std::size_t>(s)][v])
              .run();
        score_.bind(1, id)
            .bind(2, side)
            .bind(3, "GPS")
            .bind_null(4)
            .bind(5, p.gps_side[static_cast<std::size_t>(s)])
            .run();
      }
      score_.bind(1, id).bind(2, "Both").bind(3, "GPS").bind_null(4).bind(5, p.gps).run();
    }
  }

  // INSERT INTO cycles ... VALUES (?, ?, ?, ?, ?, ?), ... with one row per point of a curve.
  static std::string curve_insert(std::size_t points) {
    std::string sql =
        "INSERT INTO cycles (trial_id, side, cycle, variable, percent, value) VALUES ";
    for (std::size_t k = 0; k < points; ++k)
      sql += k ? ", (?, ?, ?, ?, ?, ?)" : "(?, ?, ?, ?, ?, ?)";
    return sql;
  }

  SqliteDatabase& db_;
  std::string options_, options_hash_;
  TrialDeleter del_;
  SqliteStatement trial_, event_, cycle_, st_, score_;
};

// ---- progress ----------------------------------------------------------------------------------

class Progress {
 public:
  Progress(std::size_t total, bool bar)
      : total_(total), bar_(bar), start_(std::chrono::steady_clock::now()) {}
  void done(const TrialResult& r) {
    ++count_;
    if (r.skipped)
      ++skipped_;
    else if (!r.ok)
      ++failed_;
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (!bar_) {
      if (r.skipped)
        std::fprintf(stderr, "batch: %zu/%zu skipped %s (unchanged)\n", count_, total_,
                     r.row.trial.c_str());
      else if (r.ok)
        std::fprintf(stderr, "batch: %zu/%zu ok %s (%.3f s)\n", count_, total_, r.row.trial.c_str(),
                     r.seconds);
      else
        std::fprintf(stderr, "batch: %zu/%zu FAILED %s: %s\n", count_, total_, r.row.trial.c_str(),
                     r.error.c_str());
      return;
    }
    const double rate = secs > 0 ? static_cast<double>(count_) / secs : 0.0;
    const double left = rate > 0 ? static_cast<double>(total_ - count_) / rate : 0.0;
    const int width = 30;
    const int filled = static_cast<int>(width * count_ / std::max<std::size_t>(total_, 1));
    std::fprintf(stderr, "\rbatch [%.*s%*s] %zu/%zu trials, %zu failed, %.1f/s, %.0f s left ",
                 filled, "##############################", width - filled, "", count_, total_,
                 failed_, rate, left);
    if (count_ == total_) std::fprintf(stderr, "\n");
  }
  std::size_t failed() const { return failed_; }
  std::size_t skipped() const { return skipped_; }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::size_t total_, count_ = 0, failed_ = 0, skipped_ = 0;
  bool bar_;
  std::chrono::steady_clock::time_point start_;
};

// ---- the run -----------------------------------------------------------------------------------

// The shard of a trial path: FNV-1a of the path, mixed by MurmurHash3's 64-bit finaliser
// before the modulo. FNV-1a's low bits are poor (bit 0 is the parity of the inputs' low
// bits, since the prime is odd), so `h % 2` put every walk00..walk04 of one folder in the same
// shard; the finaliser spreads every bit over the low ones.
std::size_t shard_of(const std::string& path, std::size_t n) {
  Fnv1a f;
  f.add(path);
  std::uint64_t h = f.h;
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  h ^= h >> 33;
  return static_cast<std::size_t>(h % n);
}

int run_batch(BatchOptions o) {
  if (o.input.empty()) throw UsageError("MANIFEST is required (see gaitkin batch --help)");
  if (o.out.empty()) throw UsageError("--out is required (see gaitkin batch --help)");
  if (o.cutoff_hz <= 0 && o.order != 2)
    throw UsageError("--order goes with --cutoff (no filter is run without a cut-off)");
  if (!o.smooth.empty()) {
    if (o.method != "gom")
      throw UsageError("--smooth goes with --method gom (the smoother solves the joints' chain)");
    check_smooth_value(o.smooth);
  }
  if (o.method == "gom") {
    if (o.kinetics)
      throw UsageError(
          "--kinetics goes with --method pig (the kinetics use Plug-in-Gait's segments)");
    if (o.body != "lower")
      throw UsageError("--body full goes with --method pig (the gom model is the lower body)");
  }
  if (!o.shard.empty()) {
    const auto slash = o.shard.find('/');
    long i = 0, n = 0;
    try {
      if (slash == std::string::npos) throw std::invalid_argument("no slash");
      std::size_t used = 0;
      i = std::stol(o.shard.substr(0, slash), &used);
      if (used != slash) throw std::invalid_argument("junk");
      n = std::stol(o.shard.substr(slash + 1), &used);
      if (used != o.shard.size() - slash - 1) throw std::invalid_argument("junk");
    } catch (const std::exception&) {
      throw UsageError("--shard: expected I/N (e.g. 2/8), got '" + o.shard + "'");
    }
    if (n < 1 || i < 1 || i > n)
      throw UsageError("--shard: expected 1 <= I <= N, got '" + o.shard + "'");
    o.shard_index = static_cast<std::size_t>(i - 1);
    o.shard_count = static_cast<std::size_t>(n);
  }
  std::error_code ec;
  const bool folder = fs::is_directory(o.input, ec);
  std::vector<ManifestRow> rows = folder ? scan_folder(o.input) : read_manifest(o.input);
  // Duplicates (the same trial twice) run once.
  std::vector<ManifestRow> unique;
  std::map<std::string, std::string> first_source;
  std::size_t duplicates = 0;
  for (ManifestRow& r : rows) {
    auto [it, fresh] = first_source.emplace(r.trial, r.source);
    if (!fresh) {
      std::fprintf(stderr, "batch: %s repeats %s (%s): run once\n", r.source.c_str(),
                   r.trial.c_str(), it->second.c_str());
      ++duplicates;
      continue;
    }
    if (shard_of(r.trial, o.shard_count) == o.shard_index) unique.push_back(std::move(r));
  }
  for (const ManifestRow& r : unique)
    if (same_file(r.trial, o.out))
      throw UsageError("--out is one of the trials; gaitkin never overwrites its input");

  if (!o.norms.empty()) {
    o.norms_data = std::make_shared<const Norms>(io::read_norms_json(o.norms));
    Fnv1a f;
    const std::string text = io::detail::read_file_text(o.norms);
    f.add(text);
    o.norms_hash = f.hex();
  }
  auto db = open_results(o.out);
  const std::string options = options_json(o);
  Fnv1a oh;
  oh.add(options);
  const std::string options_hash = oh.hex();
  // The finished trials: path -> content hash, for those done with these options.
  std::map<std::string, std::string> finished;
  {
    SqliteStatement q = db->prepare(
        "SELECT path, content_hash FROM trials WHERE status = 'ok' AND options_hash = ?");
    q.bind(1, options_hash);
    while (q.step()) finished[q.text(0)] = q.text(1);
  }

  const std::size_t jobs = o.jobs > 0 ? static_cast<std::size_t>(o.jobs)
                                      : std::max(1u, std::thread::hardware_concurrency());
  std::fprintf(stderr, "batch: %zu trials%s%s, %zu jobs, into %s\n", unique.size(),
               o.shard_count > 1 ? (" (shard " + o.shard + ")").c_str() : "",
               folder ? " found by the folder rule" : "", jobs, o.out.c_str());
  ResultWriter writer(*db, options, options_hash, static_cast<std::size_t>(o.points));
  Progress progress(unique.size(), isatty(STDERR_FILENO) != 0);

  // `jobs` threads compute, this one among them: it writes every result, one transaction per
  // trial in completion order, and computes a trial itself whenever no result is waiting, so
  // that on a machine whose cores are all computing the writer is never starved of a core.
  std::atomic<std::size_t> next{0};
  std::mutex m;
  std::condition_variable cv;
  std::deque<TrialResult> ready;
  const auto compute = [&](std::size_t i) {
    TrialResult r;
    r.row = unique[i];
    const auto t0 = std::chrono::steady_clock::now();
    // The trial's bytes, in a buffer each thread keeps (no fresh pages per trial).
    static thread_local std::vector<std::uint8_t> bytes;
    try {
      r.hash = content_hash(r.row, bytes);
      const auto f = finished.find(r.row.trial);
      if (f != finished.end() && f->second == r.hash) {
        r.skipped = true;
      } else {
        run_pipeline(o, r, bytes);
        r.ok = true;
      }
    } catch (const std::exception& e) {
      r.ok = false;
      r.error = e.what();
      if (r.hash.empty()) r.hash = "-";
    }
    if (bytes.capacity() > (64u << 20)) std::vector<std::uint8_t>().swap(bytes);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  };
  auto work = [&] {
    for (std::size_t i = next++; i < unique.size(); i = next++) {
      TrialResult r = compute(i);
      {
        std::lock_guard<std::mutex> lock(m);
        ready.push_back(std::move(r));
      }
      cv.notify_one();
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < std::min(jobs, unique.size()); ++t) pool.emplace_back(work);
  // Test hook (tests/cli/test_batch.py): GAITKIN_BATCH_STOP_AFTER=N stops the process
  // (SIGSTOP) right after its N-th commit, so a test can kill it at a known point.
  long stop_after = -1, commits = 0;
  if (const char* e = std::getenv("GAITKIN_BATCH_STOP_AFTER")) stop_after = std::atol(e);
  std::exception_ptr write_error;
  for (std::size_t done = 0; done < unique.size(); ++done) {
    std::optional<TrialResult> got;
    {
      std::unique_lock<std::mutex> lock(m);
      if (ready.empty()) {
        lock.unlock();
        const std::size_t i = write_error ? unique.size() : next++;
        if (i < unique.size()) {
          got = compute(i);
        } else {
          lock.lock();
          cv.wait(lock, [&] { return !ready.empty(); });
        }
      }
      if (!got) {
        if (!lock.owns_lock()) lock.lock();
        got = std::move(ready.front());
        ready.pop_front();
      }
    }
    const TrialResult& r = *got;
    if (!r.skipped && !write_error) {
      try {
        writer.write(r, static_cast<std::size_t>(o.points));
        if (++commits == stop_after) ::raise(SIGSTOP);
      } catch (...) {
        write_error = std::current_exception();
        next = unique.size();  // no new trials; the running ones finish
      }
    }
    if (write_error) continue;
    progress.done(r);
  }
  for (std::thread& t : pool) t.join();
  if (write_error) std::rethrow_exception(write_error);
  const std::size_t failed = progress.failed(), skipped = progress.skipped();
  std::fprintf(
      stderr, "batch: %zu trials in %.1f s: %zu processed, %zu skipped (unchanged), %zu failed%s\n",
      unique.size(), progress.seconds(), unique.size() - skipped - failed, skipped, failed,
      duplicates ? (", " + std::to_string(duplicates) + " duplicate rows").c_str() : "");
  return failed ? 1 : 0;
}

// ---- merge -------------------------------------------------------------------------------------

struct MergeOptions {
  std::vector<std::string> shards;
  std::string out;
};

// Copies each shard's trials (with their events, cycles and parameters) into --out: a trial
// already there with the same content and options is left; otherwise the one processed last
// wins. Each trial is its own transaction.
int run_merge(const MergeOptions& o) {
  for (const std::string& s : o.shards)
    if (same_file(s, o.out))
      throw UsageError("--out is one of the shards; gaitkin never overwrites its input");
  auto db = open_results(o.out);
  std::size_t copied = 0, kept = 0;
  for (const std::string& shard : o.shards) {
    {
      SqliteDatabase probe(shard, false);
      SqliteStatement v = probe.prepare("SELECT value FROM meta WHERE key = 'schema_version'");
      if (!v.step() || v.text(0) != std::to_string(kSchemaVersion))
        throw InvalidArgument("'" + shard + "' is not a gaitkin batch database of schema version " +
                              std::to_string(kSchemaVersion));
    }
    SqliteStatement attach = db->prepare("ATTACH DATABASE ? AS shard");
    attach.bind(1, shard).run();
    {
      SqliteStatement list = db->prepare(
          "SELECT s.trial_id, s.path, s.content_hash, s.options_hash, s.processed_at, "
          "m.trial_id, m.content_hash, m.options_hash, m.processed_at FROM shard.trials s LEFT "
          "JOIN main.trials m ON m.path = s.path ORDER BY s.path");
      struct Pending {
        std::int64_t id;
        std::string path;
      };
      std::vector<Pending> todo;
      while (list.step()) {
        const bool present = !list.is_null(5);
        if (present && list.text(2) == list.text(6) && list.text(3) == list.text(7)) {
          ++kept;
          continue;
        }
        if (present && list.text(8) > list.text(4)) {
          ++kept;
          continue;
        }
        todo.push_back({list.integer(0), list.text(1)});
      }
      list.reset();
      TrialDeleter del(*db, "main");
      SqliteStatement ins = db->prepare(
          "INSERT INTO main.trials (path, content_hash, options_hash, options, subject, static, "
          "visit, condition, attributes, status, error, warnings, gaitkin_version, frames, rate, "
          "first_frame, events_source, processed_at, seconds) SELECT path, content_hash, "
          "options_hash, options, subject, static, visit, condition, attributes, status, error, "
          "warnings, gaitkin_version, frames, rate, first_frame, events_source, processed_at, "
          "seconds FROM shard.trials WHERE trial_id = ?");
      SqliteStatement ev = db->prepare(
          "INSERT INTO main.events SELECT ?, side, type, frame, source FROM shard.events WHERE "
          "trial_id = ?");
      SqliteStatement cy = db->prepare(
          "INSERT INTO main.cycles SELECT ?, side, cycle, variable, percent, value FROM "
          "shard.cycles WHERE trial_id = ?");
      SqliteStatement st = db->prepare(
          "INSERT INTO main.spatiotemporal SELECT ?, side, cycle, parameter, value FROM "
          "shard.spatiotemporal WHERE trial_id = ?");
      SqliteStatement sc = db->prepare(
          "INSERT INTO main.scores SELECT ?, side, score, variable, value FROM shard.scores "
          "WHERE trial_id = ?");
      for (const Pending& p : todo) {
        db->exec("BEGIN IMMEDIATE");
        try {
          del.run(p.path);
          ins.bind(1, p.id).run();
          const std::int64_t id = db->last_insert_rowid();
          for (SqliteStatement* s : {&ev, &cy, &st, &sc}) s->bind(1, id).bind(2, p.id).run();
          db->exec("COMMIT");
        } catch (...) {
          db->exec("ROLLBACK");
          throw;
        }
        ++copied;
      }
    }
    db->exec("DETACH DATABASE shard");
  }
  std::fprintf(stderr, "batch merge: %zu shards into %s: %zu trials copied, %zu already there\n",
               o.shards.size(), o.out.c_str(), copied, kept);
  return 0;
}

}  // namespace

Command add_batch(CLI::App& app) {
  auto o = std::make_shared<BatchOptions>();
  auto mo = std::make_shared<MergeOptions>();
  CLI::App* sub = add_command(
      app, "batch", "an archive's trials through one pipeline into a SQLite database",
      "gaitkin batch MANIFEST.csv|FOLDER -o|--out results.sqlite [--jobs N] [--shard I/N]\n"
      "                     [--method pig|gom [--smooth [auto|WEIGHT]]]\n"
      "                     [--body lower|full] [--kinetics] [--fill-gaps MAXFRAMES]\n"
      "                     [--cutoff HZ [--order N]] [--points N] [--norms norms.json]\n"
      "                     [--up AXIS]\n"
      "       gaitkin batch merge SHARD.sqlite... -o|--out results.sqlite",
      "Runs every trial of MANIFEST (a CSV: trial,subject,static,visit,condition and any\n"
      "columns of your own, kept as the trial's attributes; paths relative to the manifest)\n"
      "or of FOLDER (in each folder, the .c3d named *static* is the static trial and the .vsk\n"
      "the subject; the other .c3d files are trials) through Plug-in-Gait, optionally the\n"
      "kinetics, the gait events (stored, else detected from the markers), the cycles and the\n"
      "spatiotemporal parameters, into one SQLite database (schema: docs/batch.md). A trial\n"
      "already there with the same contents and options is skipped, so a killed batch resumes;\n"
      "a trial that fails gets its error in the trials table and the batch goes on (exit code\n"
      "1 when any failed). --shard I/N runs the I-th of N shards of the trials (by path), for\n"
      "GNU parallel or a Slurm array; `gaitkin batch merge` combines the shards' databases.\n");
  // Not ->required(): `gaitkin batch merge` has neither (checked in run_batch()).
  sub->add_option("MANIFEST", o->input, "the manifest CSV, or a folder to scan")
      ->type_name("MANIFEST.csv|FOLDER")
      ->check(CLI::ExistingPath);
  add_out(sub, o->out, "results.sqlite",
          "the database (created, or added to: it keeps every earlier trial)", {}, false);
  sub->add_option("--jobs", o->jobs, "trials computed at once (default: the core count)")
      ->type_name("N")
      ->check(whole_number(1, 256));
  sub->add_option("--shard", o->shard, "process only the I-th of N shards (1 <= I <= N)")
      ->type_name("I/N");
  sub->add_option("--method", o->method,
                  "pig: Plug-in-Gait (default); gom: global optimisation of the Plug-in-Gait\n"
                  "lower body, calibrated on each row's static trial")
      ->type_name("pig|gom")
      ->check(one_of({"pig", "gom"}));
  add_smooth(sub, o->smooth,
             "--method gom: all frames together (as gaitkin angles\n"
             "--smooth; weights from the data by default)");
  sub->add_option("--body", o->body, "lower (default) or full body Plug-in-Gait")
      ->type_name("lower|full")
      ->check(one_of({"lower", "full"}));
  sub->add_flag("--kinetics", o->kinetics,
                "the kinetics too, for trials with force plates (their cycles as well)");
  add_fill_gaps(sub, o->fill_gaps, "Markers");
  add_lowpass(sub, o->cutoff_hz, o->order, false, "Markers");
  sub->add_option("--points", o->points, "points per cycle (default 101; 51 for the GPS)")
      ->type_name("N")
      ->check(whole_number(2, 1001));
  sub->add_option("--norms", o->norms,
                  "normative data (gaitkin norms): each trial's GVS and GPS in the scores table")
      ->type_name("norms.json")
      ->check(existing_file());
  add_up(sub, o->up);

  CLI::App* merge = add_command(
      *sub, "merge", "combine shard databases",
      "gaitkin batch merge SHARD.sqlite... -o|--out results.sqlite",
      "Copies the trials of each SHARD database into --out (created when missing). A trial\n"
      "already there with the same contents and options is kept; of two that differ, the one\n"
      "processed last wins.\n");
  merge->add_option("SHARD", mo->shards, "the shards' databases")
      ->required()
      ->type_name("SHARD.sqlite...")
      ->check(existing_file());
  add_out(merge, mo->out, "results.sqlite", "the merged database", {}, false)->required();
  return {sub, [o, mo, merge] { return merge->parsed() ? run_merge(*mo) : run_batch(*o); }};
}

}  // namespace gaitkin::cli
