// gaitkin.gom: chain models (JSON, the built-in lower body, Plug-in-Gait's calibrated from a
// static trial) and the trial solve of gom/batch.hpp, threads and Ctrl-C included. Its own
// translation unit: Ceres's headers compile beside the rest of the extension.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "gaitkin/gom/batch.hpp"
#include "gaitkin/gom/plugin_gait_model.hpp"
#include "gaitkin/gom/residuals.hpp"  // method="ceres"
#include "gaitkin/gom/smooth.hpp"
#include "gaitkin/io/model_json.hpp"
#include "gaitkin/pig.hpp"

namespace gaitkin_python {
namespace {

namespace gom = gaitkin::gom;

// A Plug-in-Gait model calibrated for one subject, with what its outputs need.
struct PyPigGomModel {
  gom::PigGomModel model;
  std::string prefix;
};

// Thrown from the progress callback when Python has a pending exception (Ctrl-C's
// KeyboardInterrupt, or the user's callback raising): the solve stops and the Python error,
// still set on the calling thread, is raised once the workers have finished.
struct PythonErrorPending {};

gom::Method method_of(const std::string& m) {
  if (m == "analytic") return gom::Method::Analytic;
  if (m == "ceres") return gom::Method::Ceres;
  if (m == "segment") return gom::Method::Segment;
  throw gaitkin::InvalidArgument("method: expected 'analytic', 'ceres' or 'segment', got '" + m +
                                 "'");
}

py::list names_of(const std::vector<std::string>& v) { return py::cast(v); }

// The trial solve with the GIL released; `progress` (a Python callable or None) and the
// pending-signal check run on the calling thread (the only one Python delivers signals to).
gom::TrialResult solve_released(const gom::Model& model, const gaitkin::Trial& trial,
                                gom::BatchOptions opt, const std::vector<double>& initial_q,
                                py::object progress) {
  const std::thread::id caller = std::this_thread::get_id();
  opt.progress = [&](std::size_t done, std::size_t total) {
    const bool on_caller = std::this_thread::get_id() == caller;
    if (!on_caller && progress.is_none()) return;
    py::gil_scoped_acquire gil;
    if (on_caller && PyErr_CheckSignals() != 0) throw PythonErrorPending{};
    if (!progress.is_none()) {
      try {
        progress(done, total);
      } catch (py::error_already_set& e) {
        if (!on_caller) throw gaitkin::Error(std::string("progress callback: ") + e.what());
        e.restore();  // raised again on this thread after the solve
        throw PythonErrorPending{};
      }
    }
  };
  try {
    py::gil_scoped_release release;
    return gom::solve_trial(model, trial, opt, initial_q);
  } catch (const PythonErrorPending&) {
    throw py::error_already_set();
  }
}

py::dict result_dict(const gom::Model& model, const gom::TrialResult& r,
                     const gaitkin::Trial& trial) {
  py::dict d;
  const std::size_t n = r.frame_count, k = r.dof_count, s = r.segment_count, mk = r.marker_count;
  std::vector<double> frame(n), time(n);
  for (std::size_t f = 0; f < n; ++f) {
    frame[f] = trial.frame_number(f);
    time[f] = trial.time_since_first_frame(f);
  }
  d["frame"] = py::array_t<double>(n, frame.data());
  d["time"] = py::array_t<double>(n, time.data());
  d["coordinate_names"] = names_of(r.coordinate_names);
  d["coordinates"] = py::array_t<double>({n, k}, r.q.data());
  py::array_t<bool> translation(k);
  for (std::size_t j = 0; j < k; ++j)
    translation.mutable_at(j) = model.is_translation(static_cast<int>(j));
  d["is_translation"] = translation;
  py::array_t<double> origins({n, s, std::size_t{3}});
  py::array_t<double> rotations({n, s, std::size_t{3}, std::size_t{3}});
  auto o = origins.mutable_unchecked<3>();
  auto R = rotations.mutable_unchecked<4>();
  for (std::size_t f = 0; f < n; ++f)
    for (std::size_t g = 0; g < s; ++g) {
      const gaitkin::SegmentFramed& p = r.pose(f, g);
      for (int a = 0; a < 3; ++a) {
        o(f, g, a) = p.p_lab_origin[a];
        for (int b = 0; b < 3; ++b) R(f, g, a, b) = p.R_lab_seg(a, b);
      }
    }
  std::vector<std::string> segs;
  for (const gom::Segment& g : model.segments()) segs.push_back(g.name);
  d["segment_names"] = names_of(segs);
  d["origins"] = origins;
  d["rotations"] = rotations;
  py::array_t<double> cost(n), rms(n);
  py::array_t<int> iterations(n), used(n);
  py::list status;
  for (std::size_t f = 0; f < n; ++f) {
    cost.mutable_at(f) = r.frames[f].cost;
    rms.mutable_at(f) = r.frames[f].rms_mm;
    iterations.mutable_at(f) = r.frames[f].iterations;
    used.mutable_at(f) = r.frames[f].markers_used;
    status.append(gom::to_string(r.frames[f].status));
  }
  d["cost"] = cost;
  d["rms_mm"] = rms;
  d["iterations"] = iterations;
  d["markers_used"] = used;
  d["status"] = status;
  std::vector<std::string> markers;
  for (const gom::Marker& m : model.markers()) markers.push_back(m.name);
  d["marker_names"] = names_of(markers);
  d["marker_residuals_mm"] = py::array_t<double>({n, mk}, r.marker_residuals_mm.data());
  return d;
}

gom::BatchOptions batch_options(const std::string& method, int threads, std::size_t chunk,
                                int max_iterations) {
  gom::BatchOptions o;
  o.method = method_of(method);
  o.threads = threads;
  o.chunk_frames = chunk;
  o.solver.max_iterations = max_iterations;
  if (max_iterations < 1) gaitkin::detail::throw_expected("max_iterations", ">= 1", max_iterations);
  return o;
}

std::vector<double> initial_of(py::object initial, const gom::Model& model,
                               const gaitkin::Trial& trial) {
  if (initial.is_none()) return {};
  const Array a = as_array(initial, "initial");
  const auto want_k = static_cast<py::ssize_t>(model.dof_count());
  if (a.ndim() != 2 || a.shape(0) != static_cast<py::ssize_t>(trial.frame_count()) ||
      a.shape(1) != want_k)
    throw gaitkin::InvalidArgument(gaitkin::detail::concat("initial: expected an array of shape (",
                                                           trial.frame_count(), ", ", want_k, ")"));
  return std::vector<double>(a.data(), a.data() + a.size());
}

// The Plug-in-Gait model's solve start (its cold start from the Plug-in-Gait frames unless
// `initial` is given, or the Segment method needs none).
std::vector<double> pig_initial(const PyPigGomModel& p, py::object initial,
                                const gaitkin::Trial& trial, gom::Method method) {
  std::vector<double> q0 = initial_of(initial, p.model.model, trial);
  if (initial.is_none() && method != gom::Method::Segment)
    q0 = gom::pig_gom_initial_q(p.model, trial, p.prefix);
  return q0;
}

// d["plugin_gait"]: the Plug-in-Gait-named outputs of a solved trial, in the trial's
// progression frame.
void add_pig_outputs(py::dict& d, const PyPigGomModel& p, const gom::TrialResult& r,
                     const gaitkin::Trial& trial) {
  gaitkin::LabVerticalOptions vertical;
  vertical.prefix = p.prefix;
  const gaitkin::PigProgression prog =
      gaitkin::pig_progression(trial, gaitkin::pig_find_markers(trial, p.prefix), 800.0, vertical);
  py::dict angles = table_to_dict(gom::pig_gom_table(p.model, r, trial, prog.R_lab_progression));
  angles.attr("pop")("frame");
  angles.attr("pop")("time");
  d["plugin_gait"] = angles;
}

}  // namespace

void bind_gom(py::module_& m) {
  py::class_<gom::Model>(m, "Model", "a kinematic chain: segments, joints, markers (mm)")
      .def_property_readonly("segment_names",
                             [](const gom::Model& g) {
                               std::vector<std::string> v;
                               for (const gom::Segment& s : g.segments()) v.push_back(s.name);
                               return v;
                             })
      .def_property_readonly("coordinate_names", &gom::Model::coordinate_names,
                             "<joint>_<coordinate>, in the order of the coordinates")
      .def_property_readonly("marker_names",
                             [](const gom::Model& g) {
                               std::vector<std::string> v;
                               for (const gom::Marker& k : g.markers()) v.push_back(k.name);
                               return v;
                             })
      .def_property_readonly("dof_count", &gom::Model::dof_count)
      .def(
          "write",
          [](const gom::Model& g, py::handle path) {
            gaitkin::io::write_model_json(path_of(path), g);
          },
          py::arg("path"), "writes the model as gaitkin's model JSON");

  m.def(
      "read_model",
      [](py::handle path) {
        const std::string p = path_of(path);
        require_file(p);
        return gaitkin::io::read_model_json(p);
      },
      py::arg("path"), "a chain model from gaitkin's model JSON (docs/gom.md)");
  m.def(
      "lower_body_model",
      [](const std::string& knee, const std::string& ankle) {
        return gom::lower_body_model(gom::joint_type_from_string(knee),
                                     gom::joint_type_from_string(ankle));
      },
      py::arg("knee") = "hinge", py::arg("ankle") = "universal",
      "the built-in lower-body chain (the synthetic data set's geometry)");

  py::class_<PyPigGomModel>(m, "PluginGaitModel",
                            "the Plug-in-Gait lower body as a chain, calibrated for one subject")
      .def_property_readonly("model", [](const PyPigGomModel& p) { return p.model.model; })
      .def_property_readonly("static_frames_used",
                             [](const PyPigGomModel& p) { return p.model.static_frames_used; })
      .def_property_readonly(
          "marker_spread_mm",
          [](const PyPigGomModel& p) {
            return py::array_t<double>(p.model.marker_spread_mm.size(),
                                       p.model.marker_spread_mm.data());
          },
          "per model marker, the RMS spread (mm) of its segment coordinates over the static "
          "frames");
  m.def(
      "plugin_gait_model",
      [](const PyTrial& st, py::handle subject, const std::string& knee, const std::string& ankle,
         bool heel, const std::string& prefix) {
        gaitkin::SubjectMeasurements s = measurements_from(subject, &st.trial);
        // Without heels (heel=False) a static trial may lack HEE: the feet keep the subject's
        // offsets, as `gaitkin angles --no-heel` does.
        if (heel || gaitkin::pig_static_has_heels(st.trial, prefix))
          s = gaitkin::pig_static_calibration(gaitkin::PigModel(s), st.trial, prefix).applied_to(s);
        gom::PigGomOptions o;
        o.knee = gom::joint_type_from_string(knee);
        o.ankle = gom::joint_type_from_string(ankle);
        o.heel = heel;
        o.subject_prefix = prefix;
        std::optional<gom::PigGomModel> calibrated;
        {
          py::gil_scoped_release release;
          calibrated = gom::pig_gom_calibrate(gaitkin::PigModel(s), st.trial, o);
        }
        return PyPigGomModel{std::move(*calibrated), prefix};
      },
      py::arg("static"), py::arg("subject") = py::none(), py::arg("knee") = "ball",
      py::arg("ankle") = "universal", py::arg("heel") = true, py::arg("prefix") = "",
      "the Plug-in-Gait lower body calibrated on a static trial (docs/gom.md); with "
      "heel=False the static trial may lack LHEE/RHEE, and the feet then keep the subject's "
      "StaticPlantFlex/StaticRotOff");

  m.def(
      "solve",
      [](py::object model, const PyTrial& t, const std::string& method, int threads,
         std::size_t chunk_frames, int max_iterations, py::object initial, py::object progress) {
        gom::BatchOptions opt = batch_options(method, threads, chunk_frames, max_iterations);
        if (py::isinstance<PyPigGomModel>(model)) {
          const PyPigGomModel& p = model.cast<const PyPigGomModel&>();
          const std::vector<double> q0 = pig_initial(p, initial, t.trial, opt.method);
          const gom::TrialResult r = solve_released(p.model.model, t.trial, opt, q0, progress);
          py::dict d = result_dict(p.model.model, r, t.trial);
          add_pig_outputs(d, p, r, t.trial);
          return d;
        }
        const gom::Model& g = model.cast<const gom::Model&>();
        const std::vector<double> q0 = initial_of(initial, g, t.trial);
        return result_dict(g, solve_released(g, t.trial, opt, q0, progress), t.trial);
      },
      py::arg("model"), py::arg("trial"), py::arg("method") = "analytic", py::arg("threads") = 1,
      py::arg("chunk_frames") = 100, py::arg("max_iterations") = 50,
      py::arg("initial") = py::none(), py::arg("progress") = py::none(),
      "solves every frame of a trial (gom/batch.hpp): a dict of coordinates (frames, dofs; mm "
      "and radians), origins (frames, segments, 3), rotations (frames, segments, 3, 3), per "
      "frame cost, rms_mm, iterations, markers_used, status, and marker_residuals_mm; for a "
      "PluginGaitModel also 'plugin_gait', its outputs by Vicon's names. The GIL is released; "
      "Ctrl-C stops the solve (KeyboardInterrupt) after the chunk running on the calling thread");

  m.def(
      "smooth",
      [](py::object model, const PyTrial& t, py::object weight, int threads, double max_gap_s,
         py::object initial) {
        gom::SmoothOptions opt;
        opt.frame.threads = threads;
        opt.max_gap_s = max_gap_s;
        const std::string expected =
            "weight: expected 'auto', a number >= 0 or one per coordinate, got ";
        if (py::isinstance<py::str>(weight)) {
          if (weight.cast<std::string>() != "auto")
            throw gaitkin::InvalidArgument(expected + "'" + weight.cast<std::string>() + "'");
        } else if (py::isinstance<py::bool_>(weight) || weight.is_none()) {
          throw gaitkin::InvalidArgument(expected + py::str(weight).cast<std::string>());
        } else if (py::isinstance<py::sequence>(weight) || py::isinstance<py::array>(weight)) {
          opt.weights = as_std_vector(weight, "weight");
        } else {
          opt.weight = weight.cast<double>();  // numpy scalars too
          if (!std::isfinite(opt.weight))      // NaN would mean automatic: say "auto"
            throw gaitkin::InvalidArgument(expected + gaitkin::detail::concat(opt.weight));
        }
        const bool pig = py::isinstance<PyPigGomModel>(model);
        const PyPigGomModel* p = pig ? &model.cast<const PyPigGomModel&>() : nullptr;
        const gom::Model& g = pig ? p->model.model : model.cast<const gom::Model&>();
        const std::vector<double> q0 =
            pig ? pig_initial(*p, initial, t.trial, gom::Method::Analytic)
                : initial_of(initial, g, t.trial);
        std::optional<gom::SmoothResult> r;
        {
          py::gil_scoped_release release;
          r = gom::smooth_trial(g, t.trial, opt, q0);
        }
        py::dict d = result_dict(g, r->trial, t.trial);
        if (pig) add_pig_outputs(d, *p, r->trial, t.trial);
        d["per_frame_coordinates"] = py::array_t<double>(
            {r->per_frame.frame_count, r->per_frame.dof_count}, r->per_frame.q.data());
        d["weights"] = py::array_t<double>(r->weights.size(), r->weights.data());
        d["lambda"] = py::array_t<double>(r->lambda.size(), r->lambda.data());
        d["noise_mm"] = r->noise_mm;
        d["piece"] = py::array_t<int>(r->piece.size(), r->piece.data());
        py::array_t<bool> bridged(r->bridged.size());
        for (std::size_t f = 0; f < r->bridged.size(); ++f) bridged.mutable_at(f) = r->bridged[f];
        d["bridged"] = bridged;
        d["piece_count"] = r->piece_count;
        return d;
      },
      py::arg("model"), py::arg("trial"), py::arg("weight") = "auto", py::arg("threads") = 1,
      py::arg("max_gap_s") = 0.5, py::arg("initial") = py::none(),
      "smooths a trial (gom/smooth.hpp, docs/gom.md 'Smoothing'): all frames estimated together "
      "with a penalty on each coordinate's second differences. weight: 'auto' (from the data), "
      "one number, or one per coordinate. The dict of solve() at the smoothed solution, plus "
      "per_frame_coordinates (the per-frame solve it started from), weights, lambda, noise_mm "
      "(the noise model's marker noise), piece (per frame, -1 outside every piece: NaN), "
      "bridged (frames estimated from their neighbours) and piece_count. The GIL is released; "
      "Ctrl-C is honoured when it returns");
}

}  // namespace gaitkin_python
