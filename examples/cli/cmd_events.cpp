// gaitkin events TRIAL [--detect] [--out events.csv|trial.c3d]: a trial's gait events, stored
// in its EVENT group or detected from the markers (Zeni et al. 2008), as CSV
// `side,label,frame,time` or written into a copy of the trial.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <system_error>

#include "cli.hpp"
#include "commands.hpp"
#include "gaitkin/io/trial_io.hpp"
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
  std::string in, out = "-", up;
  bool detect = false;
};

int run_events(const EventsOptions& o) {
  const std::string& in = o.in;
  const std::string& out = o.out;
  std::error_code ec;
  if (out != "-" && (in == out || std::filesystem::equivalent(in, out, ec)))
    throw UsageError("TRIAL and --out are the same file; gaitkin never overwrites its input");
  const io::TrialFormat format = io::format_from_path(out);
  Trial trial = read_input(in);
  std::vector<GaitEvent> events;
  if (!o.detect) events = gait_events_from_trial(trial);
  if (events.empty()) {
    EventDetectionOptions options;
    options.up = stated_up(o.up);
    const EventDetection d = detect_gait_events(trial, options);
    events = d.events;
    report_vertical(d.info.vertical);
    const Eigen::Vector3d& p = d.info.progression;
    std::fprintf(
        stderr,
        "events: %s %zu events from the markers (sacrum %s, left %s/%s, right %s/%s, "
        "progression %.3f %.3f %.3f from the %s, vertical %s)\n",
        o.detect ? "detected" : "no events stored; detected", events.size(), d.info.sacrum.c_str(),
        d.info.left_strike_marker.c_str(), d.info.left_off_marker.c_str(),
        d.info.right_strike_marker.c_str(), d.info.right_off_marker.c_str(), p.x(), p.y(), p.z(),
        d.info.from_travel ? "sacrum's travel" : "pelvis axis", d.info.vertical.up.name().c_str());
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
    os << "side,label,frame,time\n";
    // Frames to 1e-4 (C3D stores event times as 32-bit floats), times to 1 microsecond.
    for (const GaitEvent& e : events) {
      const double frame = std::round(e.frame * 1e4) / 1e4;
      os << side_name(e.side) << ',' << event_label(e.type) << ',' << short_decimal(frame, 4) << ','
         << short_decimal(c3d_event_time(frame, trial.rate), 6) << '\n';
    }
  });
  return 0;
}

}  // namespace

Command add_events(CLI::App& app) {
  auto o = std::make_shared<EventsOptions>();
  CLI::App* sub = add_command(
      app, "events", "gait events of a trial: stored in its EVENT group or detected (Zeni 2008)",
      "gaitkin events TRIAL [--detect] [--up AXIS] [-o|--out events.csv|trial.c3d]",
      "The foot strikes and foot offs of a trial as CSV 'side,label,frame,time' (side Left or\n"
      "Right, label 'Foot Strike' or 'Foot Off'; frame = time x rate + 1, possibly\n"
      "fractional; time in seconds with frame 1 at 0 s, as C3D stores events), on standard\n"
      "output or in --out. Events come from the trial's EVENT group; with --detect, or when\n"
      "it stores none, they are detected from the markers (Zeni et al. 2008: heel, or ankle\n"
      "without heel markers, and toe against the sacrum along the walking direction).\n");
  add_input(sub, "TRIAL", o->in, "the trial: .c3d, .trc or .csv");
  sub->add_flag("--detect", o->detect, "detect the events from the markers, ignoring stored ones");
  add_up(sub, o->up);
  add_out(sub, o->out, "events.csv|trial.c3d|-",
          "the events as CSV (default '-': standard output), or a .c3d copy of the trial\n"
          "with these events in its EVENT group (other, non-gait events are kept)",
          {"csv", "c3d"}, true);
  return {sub, [o] { return run_events(*o); }};
}

}  // namespace gaitkin::cli
