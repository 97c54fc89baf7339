// gaitkin kinect RECORDING --out FILE: tracks the retroreflective markers of a Kinect v2
// recording (IR and depth PGM frames plus the skeleton, docs/kinect.md) and writes one
// trajectory per landmark; a thin layer over io::track_recording().
#include <cstdio>
#include <string>

#include "cli.hpp"
#include "commands.hpp"
#include "gaitkin/io/camera_json.hpp"
#include "gaitkin/io/kinect_recording.hpp"
#include "gaitkin/io/trial_io.hpp"

namespace gaitkin::cli {

namespace {

struct KinectOptions {
  std::string folder, out, markers, intrinsics = "kinect-v2", frame = "camera", method = "gaitkin",
                                    undistortion = "exact", sacrum = "behind-above",
                                    walking = "toward";
};

int run_kinect(const KinectOptions& a) {
  const std::string& folder = a.folder;
  const std::string& out = a.out;
  const std::string& intr = a.intrinsics;
  const Camera camera(intr == "kinect-v2" ? kinect_v2_ir_intrinsics() : io::read_camera_json(intr));

  io::RecordingOptions opt;
  if (a.method == "thesis") opt.tracker = TrackerOptions::thesis();
  const std::string markers =
      a.markers.empty() ? (a.method == "thesis" ? "thesis-human" : "human") : a.markers;
  MarkerSet set;
  if (markers == "human")
    set = gaitkin_human_marker_set();
  else if (markers == "thesis-human")
    set = thesis_human_marker_set();
  else if (markers == "humanoid")
    set = thesis_humanoid_marker_set();
  else
    set = io::read_domains_csv(markers);
  if (a.undistortion == "eq32") opt.tracker.undistortion = Undistortion::ThesisEq32;
  const std::string& frame = a.frame;
  opt.gait_frame = frame == "gait";
  if (a.sacrum == "thesis") opt.sacrum = SacrumEstimate::ThesisLiteral;
  if (a.walking == "away") opt.tracker.walking = WalkingDirection::AwayFromCamera;

  std::vector<io::LandmarkReport> report;
  const Trial trial = io::track_recording(folder, camera, set, opt, &report);
  write_output(trial, out, "kinect");
  const std::size_t n = trial.frame_count();
  std::fprintf(stderr, "kinect: %zu frames, marker set %s, %s frame\n", n, set.name.c_str(),
               frame.c_str());
  for (const io::LandmarkReport& r : report)
    std::fprintf(stderr, "  %-6s %5zu/%zu frames tracked (%.1f %%)\n", r.name.c_str(),
                 r.frames_seen, n, n ? 100.0 * double(r.frames_seen) / double(n) : 0.0);
  if (out != "-")
    std::fprintf(stderr, "kinect: %zu landmarks x %zu frames written to %s\n", trial.point_count(),
                 n, out.c_str());
  return 0;
}

// A name from `names`, or an existing file.
CLI::Validator name_or_file(std::vector<std::string> names) {
  CLI::Validator file = existing_file();
  return CLI::Validator(
      [names, file](std::string& v) {
        for (const std::string& n : names)
          if (v == n) return std::string();
        std::string copy = v;
        if (file(copy).empty()) return std::string();
        std::string list;
        for (const std::string& n : names) list += n + ", ";
        return "expected " + list + "or an existing file, got '" + v + "'";
      },
      "");
}

}  // namespace

Command add_kinect(CLI::App& app) {
  auto o = std::make_shared<KinectOptions>();
  CLI::App* sub = add_command(
      app, "kinect", "track IR markers in a Kinect v2 recording: landmark trajectories",
      "gaitkin kinect RECORDING -o|--out markers.csv|.trc|.c3d [options]",
      "Tracks the markers of a Kinect v2 recording folder (ir_NNNNNN.pgm, depth_NNNNNN.pgm,\n"
      "frames.csv, skeleton.csv; docs/kinect.md) and writes one trajectory per landmark in mm,\n"
      "NaN (an empty cell) wherever it was not seen. A per-landmark report goes to stderr.\n");
  sub->add_option("RECORDING", o->folder, "the recording folder")
      ->required()
      ->type_name("FOLDER")
      ->check(existing_folder());
  add_out(sub, o->out, "markers.csv|.trc|.c3d", "the landmark trajectories ('-': CSV on stdout)",
          {"csv", "trc", "c3d"}, true)
      ->required();
  sub->add_option("--markers", o->markers,
                  "search domains (default human: gaitkin's domains with prediction;\n"
                  "thesis-human and humanoid are the thesis's; default with --method thesis:\n"
                  "thesis-human)")
      ->type_name("human|thesis-human|humanoid|DOMAINS.csv")
      ->check(name_or_file({"human", "thesis-human", "humanoid"}));
  sub->add_option("--intrinsics", o->intrinsics, "camera (default kinect-v2, thesis Table 3.1)")
      ->type_name("kinect-v2|camera.json")
      ->check(name_or_file({"kinect-v2"}));
  sub->add_option("--frame", o->frame,
                  "output axes (default camera: X right, Y down, Z forward; gait: x along the\n"
                  "walking path, y left, z up)")
      ->type_name("camera|gait")
      ->check(one_of({"camera", "gait"}));
  sub->add_option("--method", o->method,
                  "tracking method (default gaitkin; thesis: 3x3 opening, pixel domains, nearest\n"
                  "previous position, no prediction)")
      ->type_name("gaitkin|thesis")
      ->check(one_of({"gaitkin", "thesis"}));
  sub->add_option("--undistortion", o->undistortion,
                  "back-projection (default exact; eq32: the thesis's one-step Eq. 3.2)")
      ->type_name("exact|eq32")
      ->check(one_of({"exact", "eq32"}));
  sub->add_option("--sacrum", o->sacrum, "SACR from SpineBase (human sets; default behind-above)")
      ->type_name("behind-above|thesis")
      ->check(one_of({"behind-above", "thesis"}));
  add_walking(sub, o->walking, "walking direction relative to the camera (default toward)");
  return {sub, [o] { return run_kinect(*o); }};
}

}  // namespace gaitkin::cli
