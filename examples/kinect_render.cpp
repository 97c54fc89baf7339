// kinect_render: writes a synthetic Kinect v2 recording with its ground truth, for trying the
// thesis's pipeline without a sensor (docs/kinect.md, "The thesis's accuracy analysis").
//
//   kinect_render DIR [--frames N] [--rate HZ] [--start MM] [--end MM] [--stride S]
//                     [--skeleton-error MM] [--ir-noise X] [--seed N]
//                     [--occlude LANDMARK:FROM:TO] [--standing] [--overwrite]
//
// DIR gets the recording (ir_*.pgm, depth_*.pgm, frames.csv, skeleton.csv: the format
// `gaitkin kinect` reads), truth.csv (the twelve landmarks and SACR in the gait frame, mm, as
// `gaitkin kinect --frame gait` writes the tracked ones) and subject.json (the rendered
// subject's Plug-in-Gait measurements). An existing recording in DIR is kept unless
// --overwrite. Exit status 0, 1 on an error, 2 on a usage error.
#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include "gaitkin/io/csv.hpp"
#include "gaitkin/io/kinect_recording.hpp"
#include "gaitkin/io/subject_json.hpp"
#include "gaitkin/kinect/render.hpp"

namespace {

const char* const kUsage =
    "usage: kinect_render DIR [--frames N] [--rate HZ] [--start MM] [--end MM] [--stride S]\n"
    "                         [--skeleton-error MM] [--ir-noise X] [--seed N]\n"
    "                         [--occlude LANDMARK:FROM:TO] [--standing] [--overwrite]\n"
    "Writes a synthetic Kinect v2 recording of a subject walking toward the sensor into DIR\n"
    "(frames, skeleton), its truth (truth.csv, gait frame, mm) and the subject (subject.json).\n"
    "  --frames N            frames to render (default 30)\n"
    "  --rate HZ             frame rate (default 30, the Kinect v2's)\n"
    "  --start MM, --end MM  pelvis distance from the sensor at the first and last frame\n"
    "                        (default 2600 and 1700)\n"
    "  --stride S            duration of a gait cycle in seconds (default 1.1)\n"
    "  --skeleton-error MM   SD of the skeleton joints' error, per axis (default 20)\n"
    "  --ir-noise X          SD of the IR noise, of full brightness (default 0.015)\n"
    "  --seed N              of every random draw (default 1)\n"
    "  --occlude L:FROM:TO   hide landmark L (RASI ... LTOE) in frames FROM to TO-1\n"
    "  --standing            stand still at --start instead (joints at 0, feet flat): a\n"
    "                        static trial for `gaitkin angles --method gom --static`\n"
    "  --overwrite           replace a recording already in DIR\n";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

double number(const char* opt, const char* text, double lo, double hi) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || errno == ERANGE || !(v >= lo && v <= hi))
    throw UsageError(std::string(opt) + ": expected a number from " + gaitkin::detail::concat(lo) +
                     " to " + gaitkin::detail::concat(hi) + ", got '" + text + "'");
  return v;
}

int whole(const char* opt, const char* text, double lo, double hi) {
  const double v = number(opt, text, lo, hi);
  if (v != static_cast<double>(static_cast<long>(v)))
    throw UsageError(std::string(opt) + ": expected a whole number, got '" + text + "'");
  return static_cast<int>(v);
}

void occlusion(const char* text, gaitkin::KinectWalkOptions& o) {
  const std::string s = text;
  const auto a = s.find(':'), b = s.find(':', a == std::string::npos ? a : a + 1);
  if (a == std::string::npos || b == std::string::npos)
    throw UsageError("--occlude: expected LANDMARK:FROM:TO, got '" + s + "'");
  o.occluded = s.substr(0, a);
  bool known = false;
  for (const char* l : gaitkin::kKinectWalkLandmarks) known |= o.occluded == l;
  if (!known)
    throw UsageError("--occlude: expected a landmark RASI ... LTOE, got '" + o.occluded + "'");
  o.occl_from = whole("--occlude FROM", s.substr(a + 1, b - a - 1).c_str(), 0, 1e6);
  o.occl_to = whole("--occlude TO", s.substr(b + 1).c_str(), 0, 1e6);
  if (o.occl_to <= o.occl_from)
    throw UsageError("--occlude: expected TO after FROM, got '" + s + "'");
}

int run(int argc, char** argv) {
  gaitkin::KinectWalkOptions o;
  std::string dir;
  bool overwrite = false, walk_given = false;
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    const auto value = [&]() -> const char* {
      if (i + 1 >= argc) throw UsageError(std::string(a) + ": expected a value");
      return argv[++i];
    };
    if (!std::strcmp(a, "--help") || !std::strcmp(a, "-h")) {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (!std::strcmp(a, "--frames")) {
      o.frames = whole(a, value(), 2, 100000);
    } else if (!std::strcmp(a, "--rate")) {
      o.rate = number(a, value(), 1, 1000);
    } else if (!std::strcmp(a, "--start")) {
      o.start_mm = number(a, value(), 800, 4500);
    } else if (!std::strcmp(a, "--end")) {
      o.end_mm = number(a, value(), 800, 4500);
      walk_given = true;
    } else if (!std::strcmp(a, "--stride")) {
      o.stride_s = number(a, value(), 0.3, 5);
      walk_given = true;
    } else if (!std::strcmp(a, "--skeleton-error")) {
      o.skeleton_error_mm = number(a, value(), 0, 200);
    } else if (!std::strcmp(a, "--ir-noise")) {
      o.ir_noise = number(a, value(), 0, 0.5);
    } else if (!std::strcmp(a, "--seed")) {
      o.seed = static_cast<unsigned>(whole(a, value(), 0, 4294967295.0));
    } else if (!std::strcmp(a, "--occlude")) {
      occlusion(value(), o);
    } else if (!std::strcmp(a, "--standing")) {
      o.standing = true;
    } else if (!std::strcmp(a, "--overwrite")) {
      overwrite = true;
    } else if (a[0] == '-' && a[1] != '\0') {
      throw UsageError(std::string("unknown option ") + a);
    } else if (dir.empty()) {
      dir = a;
    } else {
      throw UsageError(std::string("one DIR only, got a second: ") + a);
    }
  }
  if (dir.empty()) throw UsageError("expected DIR, the folder to write");
  if (o.standing && walk_given)
    throw UsageError("--end and --stride describe the walk: a --standing subject stays at --start");
  if (o.occl_to > o.frames)
    throw UsageError("--occlude: TO is beyond the last frame (" + std::to_string(o.frames) + ")");
  struct stat st {};
  if (::stat((dir + "/frames.csv").c_str(), &st) == 0 && !overwrite)
    throw gaitkin::InvalidArgument(dir +
                                   " holds a recording already (frames.csv): kept; give "
                                   "--overwrite to replace it");
  if (::mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST)
    throw gaitkin::IoError(dir, std::strerror(errno));

  const gaitkin::Camera cam(gaitkin::kinect_v2_ir_intrinsics());
  gaitkin::KinectWalkRenderer renderer(cam, o);
  const auto frames = gaitkin::io::write_rendered_recording(renderer, dir);
  gaitkin::io::write_csv(dir + "/truth.csv", gaitkin::kinect_walk_truth(frames, o.rate, true));
  gaitkin::io::write_subject_json(dir + "/subject.json", gaitkin::kinect_walk_subject());
  std::fprintf(stderr,
               "kinect_render: %d frames at %g Hz, %s, skeleton error %g mm, seed %u%s "
               "-> %s (recording, truth.csv, subject.json)\n",
               o.frames, o.rate,
               (o.standing ? "standing at " + gaitkin::detail::concat(o.start_mm) + " mm"
                           : gaitkin::detail::concat(o.start_mm, " to ", o.end_mm, " mm"))
                   .c_str(),
               o.skeleton_error_mm, o.seed,
               o.occl_from >= 0
                   ? (", " + o.occluded + " hidden in frames " + std::to_string(o.occl_from) + "-" +
                      std::to_string(o.occl_to - 1))
                         .c_str()
                   : "",
               dir.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "kinect_render: %s\n%s", e.what(), kUsage);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kinect_render: %s\n", e.what());
    return 1;
  }
}
