// gaitkin events TRIAL [--detect] [--source auto|plates|markers] [--out events.csv|trial.c3d]:
// a trial's gait events, stored in its EVENT group or detected from its force plates and its
// markers (Zeni et al. 2008), as CSV `side,label,frame,time,source` or written into a copy of
// the trial.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <system_error>

#include "cli.hpp"
#include "commands.hpp"
#include "gaitkin/detail/ascii.hpp"
#include "gaitkin/io/force_plates.hpp"
#include "gaitkin/io/trial_io.hpp"
#include "gaitkin/pig/plate_contacts.hpp"
#include "gaitkin/signal/events.hpp"

namespace gaitkin::cli {

/// `v` with `decimals` decimals, trailing zeros dropped ("377", "29.5", "372.2835").
std::string short_decimal(double v, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  std::string s(buffer);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

namespace {

struct EventsOptions {
  std::string in, out = "-", up, source = "auto", prefix, match = "height";
  double threshold = 20.0;
  bool detect = false;
};

// A contact must peak above this to give events: below it a plate carries crosstalk or a
// touch (gait-pig-nz's plate 1 peaks at 35 N from its neighbour's load).
constexpr double kMinContactPeakN = 100.0;

// The events of the trial's analog foot switches (channels LFS, RFS, LFSW, RFSW, "Left Foot
// Switch", "Right Foot Switch"), one stderr line per switch that gives none.
std::vector<GaitEvent> switch_events(const Trial& trial) {
  std::vector<GaitEvent> out;
  const auto rows = static_cast<std::size_t>(trial.analog.samples.rows());
  if (rows == 0 || trial.frame_count() == 0 || rows % trial.frame_count() != 0) return out;
  const std::size_t spf = rows / trial.frame_count();
  for (std::size_t c = 0; c < trial.analog.labels.size(); ++c) {
    const std::string l = gaitkin::detail::ascii_lower(trial.analog.labels[c]);
    Side side;
    if (l == "lfs" || l == "lfsw" || l == "left foot switch")
      side = Side::Left;
    else if (l == "rfs" || l == "rfsw" || l == "right foot switch")
      side = Side::Right;
    else
      continue;
    std::vector<double> x(rows);
    for (std::size_t k = 0; k < rows; ++k)
      x[k] = trial.analog.samples(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(c));
    const FootSwitchReading r = foot_switch_events(x, spf, trial.first_frame, side);
    if (!r.problem.empty())
      std::fprintf(stderr, "events: foot switch %s gives no events: %s\n",
                   trial.analog.labels[c].c_str(), r.problem.c_str());
    out.insert(out.end(), r.events.begin(), r.events.end());
  }
  return out;
}

// The strikes and offs of the trial's force-plate contacts (raw channels: Vicon detects plate
// events without the ZERO baseline), one line per plate used on stderr.
std::vector<GaitEvent> plate_events(const Trial& trial, const EventsOptions& o) {
  std::vector<GaitEvent> out;
  std::vector<ForcePlate> plates = io::read_force_plates(trial, {io::PlateBaseline::None});
  if (plates.empty()) return out;
  const TrialPlates tp = trial_plate_wrenches(trial, std::move(plates), true);
  PlateContactOptions co;
  co.threshold_N = o.threshold;
  co.prefix = o.prefix;
  const std::size_t spf = tp.samples_per_frame;
  for (const PlateContact& c : plate_contacts(trial, tp, co)) {
    if (!c.side || c.peak_force_N < kMinContactPeakN) {
      std::fprintf(stderr, "events: plate %d frames %g-%g gives no events: %s\n", c.plate,
                   trial.frame_number(c.first), trial.frame_number(c.last),
                   !c.side ? c.reason.c_str() : "its peak is under 100 N");
      continue;
    }
    const PlateForceSamples fs = plate_force_samples(tp, c.plate, c.first, c.last);
    for (const GaitEvent& e : force_plate_events(fs.normal_force_N, fs.peak_sample, spf,
                                                 trial.first_frame, *c.side, o.threshold))
      out.push_back(e);
  }
  return out;
}

int run_events(const EventsOptions& o) {
  const std::string& in = o.in;
  const std::string& out = o.out;
  if (out != "-" && same_file(in, out))
    throw UsageError("TRIAL and --out are the same file; gaitkin never overwrites its input");
  const io::TrialFormat format = io::format_from_path(out);
  Trial trial = read_input(in);
  std::vector<GaitEvent> events;
  // --source plates|markers forces detection from that source.
  const bool detect = o.detect || o.source != "auto";
  if (!detect) events = gait_events_from_trial(trial);
  if (events.empty()) {
    std::vector<GaitEvent> plate;
    if (o.source != "markers") plate = plate_events(trial, o);
    if (o.source == "plates" && plate.empty())
      throw UsageError("--source plates: no force-plate contact gives events in '" + o.in + "'");
    std::vector<GaitEvent> markers;
    if (o.source != "plates") {
      EventDetectionOptions options;
      options.up = stated_up(o.up);
      const EventDetection d = detect_gait_events(trial, options);
      markers = d.events;
      report_vertical(d.info.vertical);
      const Eigen::Vector3d& p = d.info.progression;
      std::fprintf(stderr,
                   "events: %s %zu events from the markers (sacrum %s, left %s/%s, right %s/%s, "
                   "progression %.3f %.3f %.3f from the %s, vertical %s)\n",
                   detect ? "detected" : "no events stored; detected", markers.size(),
                   d.info.sacrum.c_str(), d.info.left_strike_marker.c_str(),
                   d.info.left_off_marker.c_str(), d.info.right_strike_marker.c_str(),
                   d.info.right_off_marker.c_str(), p.x(), p.y(), p.z(),
                   d.info.from_travel ? "sacrum's travel" : "pelvis axis",
                   d.info.vertical.up.name().c_str());
    }
    // The plate events propagated to the cycles off the plates (auto).
    std::vector<GaitEvent> propagated;
    if (o.source == "auto" && !plate.empty()) {
      EventPropagationOptions po;
      po.prefix = o.prefix;
      po.vertical_velocity = o.match == "velocity";
      EventDetectionOptions d;
      d.up = stated_up(o.up);
      propagated = propagate_events(trial, plate, po, d);
    }
    std::vector<GaitEvent> switches;
    if (o.source == "auto") switches = switch_events(trial);
    // Earlier sources win over later ones for the same step (within 0.25 s): plates, foot
    // switches, propagated events, markers.
    const double tol = 0.25 * trial.rate;
    const std::vector<GaitEvent> measured = merge_events(plate, switches, tol);
    const std::vector<GaitEvent> firm = merge_events(measured, propagated, tol);
    events = merge_events(firm, markers, tol);
    if (!plate.empty() || !switches.empty())
      std::fprintf(stderr,
                   "events: %zu events from force plates (%g N), %zu from foot switches, %zu "
                   "propagated, %zu from the markers\n",
                   plate.size(), o.threshold, measured.size() - plate.size(),
                   firm.size() - measured.size(), events.size() - firm.size());
  }
  if (format == io::TrialFormat::C3d) {
    // Keep the events that are not gait events ("General" and others), replace the rest.
    std::vector<Event> kept;
    for (const Event& e : trial.events) {
      Trial probe;
      probe.rate = trial.rate;
      probe.events = {e};
      if (gait_events_from_trial(probe).empty()) kept.push_back(e);
    }
    std::string subject;
    if (!trial.events.empty()) subject = trial.events.front().subject;
    for (const Event& e : trial_events_from(events, trial.rate, subject)) kept.push_back(e);
    trial.events = kept;
    io::write_trial(trial, out, command_line());
    std::fprintf(stderr, "events: %zu gait events written to %s\n", events.size(), out.c_str());
    return 0;
  }
  io::detail::write_output(out, [&](std::ostream& os) {
    os << "side,label,frame,time,source\n";
    // Frames to 1e-4 (C3D stores event times as 32-bit floats), times to 1 microsecond.
    for (const GaitEvent& e : events) {
      const double frame = std::round(e.frame * 1e4) / 1e4;
      os << side_name(e.side) << ',' << event_label(e.type) << ',' << short_decimal(frame, 4) << ','
         << short_decimal(c3d_event_time(frame, trial.rate), 6) << ','
         << event_source_name(e.source) << '\n';
    }
  });
  return 0;
}

}  // namespace

Command add_events(CLI::App& app) {
  auto o = std::make_shared<EventsOptions>();
  CLI::App* sub = add_command(
      app, "events", "gait events of a trial: stored in its EVENT group or detected (Zeni 2008)",
      "gaitkin events TRIAL [--detect] [--source auto|plates|markers] [--threshold N]\n"
      "                     [--up AXIS] [--prefix SUBJECT:] [-o|--out events.csv|trial.c3d]",
      "The foot strikes and foot offs of a trial as CSV 'side,label,frame,time,source' (side\n"
      "Left or Right, label 'Foot Strike' or 'Foot Off'; frame = time x rate + 1, possibly\n"
      "fractional; time in seconds with frame 1 at 0 s, as C3D stores events; source stored,\n"
      "plate or markers), on standard output or in --out. Events come from the trial's EVENT\n"
      "group; with --detect, or when it stores none, from the force plates (the analog sample\n"
      "where a contact's vertical force crosses --threshold, 20 N, as Vicon detects them),\n"
      "propagated from those to the other cycles by matching the foot markers' pattern around\n"
      "them (Nexus's autocorrelation), from analog foot switches (LFS, RFS) that carry a\n"
      "contact signal, and for the remaining steps from the markers (Zeni et al. 2008: heel,\n"
      "or ankle without heel markers, and toe against the sacrum).\n");
  add_input(sub, "TRIAL", o->in, "the trial: .c3d, .trc or .csv");
  sub->add_flag("--detect", o->detect,
                "detect the events from the plates and markers, ignoring stored ones");
  sub->add_option("--source", o->source,
                  "what detects them: auto (default: plates, propagated from them, then\n"
                  "markers for the other steps), plates (only) or markers (only)")
      ->check(one_of({"auto", "plates", "markers"}))
      ->type_name("auto|plates|markers");
  sub->add_option("--threshold", o->threshold,
                  "vertical force (N) a plate event crosses (default 20)")
      ->check(positive_number())
      ->type_name("N");
  sub->add_option("--match", o->match,
                  "what propagation matches besides the forward velocity of the foot markers:\n"
                  "their height (default, as Nexus) or their vertical velocity (stairs)")
      ->check(one_of({"height", "velocity"}))
      ->type_name("height|velocity");
  add_prefix(sub, o->prefix);
  add_up(sub, o->up);
  add_out(sub, o->out, "events.csv|trial.c3d|-",
          "the events as CSV (default '-': standard output), or a .c3d copy of the trial\n"
          "with these events in its EVENT group (other, non-gait events are kept)",
          {"csv", "c3d"}, true);
  return {sub, [o] { return run_events(*o); }};
}

}  // namespace gaitkin::cli
