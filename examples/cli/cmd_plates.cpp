// gaitkin plates TRIAL [--out plates.csv] [--per sample|frame] [--threshold N]: the force plates
// of a C3D trial, per analog sample or per point frame, as CSV in lab axes, then the contacts
// on stderr.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <system_error>

#include "cli.hpp"
#include "commands.hpp"
#include "gaitkin/io/detail/text.hpp"
#include "gaitkin/io/force_plates.hpp"
#include "gaitkin/pig/plate_contacts.hpp"

namespace gaitkin::cli {
namespace {

struct PlatesOptions {
  std::string in, out = "-", per = "sample", prefix;
  double threshold = 20.0;
};

int run_plates(const PlatesOptions& o) {
  if (o.out != "-" && same_file(o.in, o.out))
    throw UsageError("TRIAL and --out are the same file; gaitkin never overwrites its input");
  const Trial trial = read_input(o.in);
  std::vector<ForcePlate> plates = io::read_force_plates(trial);
  if (plates.empty())
    throw UsageError(o.in +
                     " has no force plates (no FORCE_PLATFORM group, or its USED is not 1 to 64)");
  report_plate_notes(plates, "plates");
  const bool per_frame = o.per == "frame";
  const TrialPlates tp = trial_plate_wrenches(trial, std::move(plates), !per_frame);
  const std::size_t spf = tp.samples_per_frame;
  io::detail::write_output(o.out, [&](std::ostream& os) {
    os << "plate,frame,sample,time,Fx,Fy,Fz,Mx,My,Mz,COPx,COPy,COPz,Tz\n";
    std::string line;
    for (std::size_t p = 0; p < tp.plates.size(); ++p) {
      const ForcePlate& plate = tp.plates[p];
      const std::vector<PlateWrench>& ws = per_frame ? tp.per_frame[p] : tp.per_sample[p];
      for (std::size_t i = 0; i < ws.size(); ++i) {
        const PlateWrench& w = ws[i];
        // The sample's (fractional) frame number and its time since the first frame.
        const double steps =
            per_frame ? static_cast<double>(i) : static_cast<double>(i) / static_cast<double>(spf);
        const std::size_t sample = per_frame ? i * spf + 1 : i + 1;
        line.clear();
        line += std::to_string(plate.number);
        line += ',';
        io::detail::append_number(line, trial.first_frame + steps);
        line += ',';
        line += std::to_string(sample);
        line += ',';
        io::detail::append_number(line, steps / trial.rate);
        for (int k = 0; k < 3; ++k) {
          line += ',';
          io::detail::append_number(line, w.force[k]);
        }
        for (int k = 0; k < 3; ++k) {
          line += ',';
          io::detail::append_number(line, w.moment[k]);
        }
        const Eigen::Vector3d cop = centre_of_pressure(plate, w, o.threshold);
        for (int k = 0; k < 3; ++k) {
          line += ',';
          io::detail::append_number(line, cop[k]);
        }
        line += ',';
        io::detail::append_number(line, free_moment(plate, w, o.threshold));
        line += '\n';
        os << line;
      }
    }
  });
  PlateContactOptions co;
  co.threshold_N = o.threshold;
  co.prefix = o.prefix;
  const std::vector<PlateContact> contacts = plate_contacts(trial, tp, co);
  std::fprintf(stderr, "plates: %zu contact%s above %g N\n", contacts.size(),
               contacts.size() == 1 ? "" : "s", o.threshold);
  for (const PlateContact& c : contacts)
    std::fprintf(stderr, "  plate %d  %-5s frames %g-%g  peak %.0f N  %s\n", c.plate,
                 c.side ? side_name(*c.side) : "-", trial.frame_number(c.first),
                 trial.frame_number(c.last), c.peak_force_N,
                 c.valid ? "valid" : ("not used: " + c.reason).c_str());
  return 0;
}

}  // namespace

Command add_plates(CLI::App& app) {
  auto o = std::make_shared<PlatesOptions>();
  CLI::App* sub = add_command(
      app, "plates", "force plates of a trial: forces, moments, centre of pressure, contacts",
      "gaitkin plates TRIAL [--per sample|frame] [--threshold N] [-o|--out plates.csv]",
      "Every force plate of a C3D trial (FORCE_PLATFORM types 1 to 4) as CSV\n"
      "'plate,frame,sample,time,Fx,Fy,Fz,Mx,My,Mz,COPx,COPy,COPz,Tz': plate from 1; frame\n"
      "fractional for samples; sample from 1; time = (frame - first frame) / rate; the force\n"
      "the plate applies to the subject (N) and its moment about the centre of the plate's\n"
      "working surface (N.mm), both in lab axes; the centre of pressure (mm, lab) and the\n"
      "free moment about the surface normal (N.mm), empty while the normal force is below\n"
      "--threshold. Per frame, each value is the mean of the frame's samples centred on its\n"
      "first one, as Vicon Nexus computes its GroundReactionForce. Then, on stderr, the\n"
      "contacts: plate, foot, first and last frame, and whether kinetics may use it.\n");
  add_input(sub, "TRIAL", o->in, "the trial: a .c3d file with a FORCE_PLATFORM group");
  sub->add_option("--per", o->per, "sample (default) or frame")
      ->check(one_of({"sample", "frame"}))
      ->type_name("sample|frame");
  sub->add_option("--threshold", o->threshold,
                  "normal force (N) above which the centre of pressure is defined and a\n"
                  "frame is in contact (default 20)")
      ->check(positive_number())
      ->type_name("N");
  add_prefix(sub, o->prefix);
  add_out(sub, o->out, "plates.csv|-", "the CSV (default '-': standard output)", {"csv"}, true);
  return {sub, [o] { return run_plates(*o); }};
}

}  // namespace gaitkin::cli
