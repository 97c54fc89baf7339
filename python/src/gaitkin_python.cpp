// The `gaitkin` Python package's extension module (`gaitkin._gaitkin`): pybind11 bindings of the
// C++ headers, numpy in and out, nothing computed here that the library does not compute. The
// Python-facing conventions (names, shapes, exceptions, the zero-copy views and their rule) are
// docs/python.md; the package's own Python code is python/gaitkin/__init__.py.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "gaitkin/io/c3d.hpp"
#include "gaitkin/io/csv.hpp"
#include "gaitkin/io/force_plates.hpp"
#include "gaitkin/io/subject_file.hpp"
#include "gaitkin/io/trial_io.hpp"
#include "gaitkin/pig.hpp"
#include "gaitkin/rotation.hpp"
#include "gaitkin/signal/cycles.hpp"
#include "gaitkin/signal/events.hpp"
#include "gaitkin/signal/filter.hpp"
#include "gaitkin/signal/gap_fill.hpp"
#include "gaitkin/signal/spline.hpp"
#include "gaitkin/stats/agreement.hpp"
#include "gaitkin/stats/measures.hpp"
#include "gaitkin/subject.hpp"
#include "gaitkin/version.hpp"

namespace py = pybind11;
using namespace gaitkin_python;

namespace {

// ---- the trial -------------------------------------------------------------------------------

const char* kind_name(gaitkin::PointKind k) {
  switch (k) {
    case gaitkin::PointKind::Marker:
      return "marker";
    case gaitkin::PointKind::Angle:
      return "angle";
    case gaitkin::PointKind::Force:
      return "force";
    case gaitkin::PointKind::Moment:
      return "moment";
    case gaitkin::PointKind::Power:
      return "power";
    case gaitkin::PointKind::Scalar:
      return "scalar";
    case gaitkin::PointKind::Reaction:
      return "reaction";
    case gaitkin::PointKind::ModelOutput:
      break;
  }
  return "model_output";
}

gaitkin::PointKind kind_from_name(const std::string& s) {
  for (gaitkin::PointKind k :
       {gaitkin::PointKind::Marker, gaitkin::PointKind::Angle, gaitkin::PointKind::Force,
        gaitkin::PointKind::Moment, gaitkin::PointKind::Power, gaitkin::PointKind::Scalar,
        gaitkin::PointKind::Reaction, gaitkin::PointKind::ModelOutput})
    if (s == kind_name(k)) return k;
  throw gaitkin::InvalidArgument(
      "point kind: expected one of marker, angle, force, moment, power, scalar, reaction, "
      "model_output, got '" +
      s + "'");
}

py::object parameter_value(const gaitkin::Parameter& p) {
  if (p.type == gaitkin::ParameterType::Char) {
    if (p.strings.size() == 1 && p.dimensions.size() <= 1) return py::str(p.strings[0]);
    return py::cast(p.strings);
  }
  if (p.numbers.size() == 1 && p.dimensions.empty()) return py::float_(p.numbers[0]);
  return py::cast(p.numbers);
}

// ---- Plug-in-Gait --------------------------------------------------------------------------

// ---- rotations ------------------------------------------------------------------------------

py::array euler_angles_py(py::handle R_in, const std::string& seq_name) {
  const gaitkin::Sequence seq = gaitkin::sequence_from_string(seq_name);
  const Array R = as_array(R_in, "euler_angles");
  if (R.ndim() < 2 || R.shape(R.ndim() - 1) != 3 || R.shape(R.ndim() - 2) != 3)
    throw gaitkin::InvalidArgument("euler_angles: expected an array of shape (..., 3, 3)");
  std::vector<py::ssize_t> shape(R.shape(), R.shape() + R.ndim() - 1);
  shape.back() = 3;
  py::array_t<double> out(shape);
  const std::size_t n = static_cast<std::size_t>(R.size() / 9);
  const double* in = R.data();
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i) {
      // numpy's (3, 3) is row-major: R[i][j] at 3 i + j.
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> M(in + 9 * i);
      Eigen::Map<Eigen::Vector3d>(o + 3 * i) = gaitkin::euler_angles(M, seq);
    }
  }
  return out;
}

py::array rotation_from_euler_py(py::handle a_in, const std::string& seq_name) {
  const gaitkin::Sequence seq = gaitkin::sequence_from_string(seq_name);
  const Array a = as_array(a_in, "rotation_from_euler");
  if (a.ndim() < 1 || a.shape(a.ndim() - 1) != 3)
    throw gaitkin::InvalidArgument("rotation_from_euler: expected an array of shape (..., 3)");
  std::vector<py::ssize_t> shape(a.shape(), a.shape() + a.ndim());
  shape.push_back(3);
  py::array_t<double> out(shape);
  const std::size_t n = static_cast<std::size_t>(a.size() / 3);
  const double* in = a.data();
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i) {
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(o + 9 * i) =
          gaitkin::rotation_from_euler(Eigen::Map<const Eigen::Vector3d>(in + 3 * i), seq);
    }
  }
  return out;
}

// ---- statistics -----------------------------------------------------------------------------

py::dict estimate(const gaitkin::stats::Estimate& e) {
  py::dict d;
  d["value"] = e.value;
  d["lo"] = e.lo;
  d["hi"] = e.hi;
  return d;
}

struct Pair {
  Array x, y;
};
Pair pair_of(py::handle reference, py::handle test) {
  Pair p{as_array(reference, "reference"), as_array(test, "test")};
  as_vector(p.x, "reference");
  as_vector(p.y, "test");
  if (p.x.shape(0) != p.y.shape(0))
    throw gaitkin::InvalidArgument(
        gaitkin::detail::concat("expected reference and test of the same length, got ",
                                p.x.shape(0), " and ", p.y.shape(0)));
  return p;
}

// ---- signals ----------------------------------------------------------------------------------

gaitkin::FilterType filter_type(const std::string& btype) {
  if (btype == "low" || btype == "lowpass") return gaitkin::FilterType::LowPass;
  if (btype == "high" || btype == "highpass") return gaitkin::FilterType::HighPass;
  throw gaitkin::InvalidArgument(
      "btype: expected 'low' or 'high' (band filters are not "
      "implemented), got '" +
      btype + "'");
}

// Applies `f` (a 1-D filter) along `axis` of `x`, scipy's argument convention.
template <typename F>
py::array along_axis(py::handle x_in, int axis, F&& f) {
  const Array x = as_array(x_in, "x");
  const int nd = static_cast<int>(x.ndim());
  if (nd == 0) throw gaitkin::InvalidArgument("x: expected at least one dimension");
  if (axis < 0) axis += nd;
  if (axis < 0 || axis >= nd)
    throw gaitkin::InvalidArgument(
        gaitkin::detail::concat("axis: expected -", nd, " .. ", nd - 1, ", got ", axis));
  py::array_t<double> out(std::vector<py::ssize_t>(x.shape(), x.shape() + nd));
  const py::ssize_t n = x.shape(axis);
  py::ssize_t inner = 1;
  for (int d = axis + 1; d < nd; ++d) inner *= x.shape(d);
  const py::ssize_t outer = x.size() / std::max<py::ssize_t>(1, n * inner);
  const double* in = x.data();
  double* o = out.mutable_data();
  std::vector<double> line(static_cast<std::size_t>(n));
  for (py::ssize_t a = 0; a < outer; ++a)
    for (py::ssize_t b = 0; b < inner; ++b) {
      for (py::ssize_t i = 0; i < n; ++i)
        line[static_cast<std::size_t>(i)] = in[(a * n + i) * inner + b];
      const std::vector<double> y = f(line);
      for (py::ssize_t i = 0; i < n; ++i)
        o[(a * n + i) * inner + b] = y[static_cast<std::size_t>(i)];
    }
  return out;
}

// scipy's padlen: None for the default (3 x the filter's length), else >= 0.
long padlen_of(py::handle padlen) {
  if (padlen.is_none()) return -1;
  const long p = py::cast<long>(padlen);
  if (p < 0)
    throw gaitkin::InvalidArgument(gaitkin::detail::concat("padlen: expected >= 0, got ", p));
  return p;
}

// ---- events and cycles ------------------------------------------------------------------------

py::list events_to_list(const std::vector<gaitkin::GaitEvent>& events) {
  py::list out;
  for (const gaitkin::GaitEvent& e : events) {
    py::dict d;
    d["side"] = gaitkin::side_name(e.side);
    d["type"] = gaitkin::event_label(e.type);
    d["frame"] = e.frame;
    d["source"] = gaitkin::event_source_name(e.source);
    out.append(d);
  }
  return out;
}

std::vector<gaitkin::GaitEvent> events_from_list(py::handle events) {
  std::vector<gaitkin::GaitEvent> out;
  for (py::handle h : events) {
    const py::dict d = py::reinterpret_borrow<py::dict>(h);
    gaitkin::GaitEvent e;
    const std::string side = py::cast<std::string>(d["side"]);
    if (side == "Left" || side == "L")
      e.side = gaitkin::Side::Left;
    else if (side == "Right" || side == "R")
      e.side = gaitkin::Side::Right;
    else
      throw gaitkin::InvalidArgument("event side: expected 'Left' or 'Right', got '" + side + "'");
    const std::string type = py::cast<std::string>(d["type"]);
    if (type == "Foot Strike")
      e.type = gaitkin::GaitEventType::FootStrike;
    else if (type == "Foot Off")
      e.type = gaitkin::GaitEventType::FootOff;
    else
      throw gaitkin::InvalidArgument("event type: expected 'Foot Strike' or 'Foot Off', got '" +
                                     type + "'");
    e.frame = py::cast<double>(d["frame"]);
    out.push_back(e);
  }
  gaitkin::detail::sort_events(out);
  return out;
}

// ---- gap filling, resampling, spatiotemporal parameters, tables ------------------------------

gaitkin::SplineBoundary boundary_of(const std::string& b) {
  if (b == "not-a-knot") return gaitkin::SplineBoundary::NotAKnot;
  if (b == "natural") return gaitkin::SplineBoundary::Natural;
  throw gaitkin::InvalidArgument("boundary: expected 'not-a-knot' or 'natural', got '" + b + "'");
}

py::dict marker_fill_report(const gaitkin::MarkerFillReport& m) {
  py::dict d;
  d["label"] = m.label;
  py::list gaps;
  for (const gaitkin::GapRecord& g : m.gaps) {
    py::dict r;
    r["first"] = g.gap.first;
    r["length"] = g.gap.length;
    r["outcome"] = gaitkin::gap_outcome_name(g.outcome);
    r["filled"] = g.filled_frames;
    gaps.append(r);
  }
  d["gaps"] = gaps;
  d["filled_frames"] = m.filled_frames();
  d["missing_frames"] = m.missing_frames();
  return d;
}

py::dict cycle_parameters(const gaitkin::SpatiotemporalCycle& c) {
  py::dict d;
  d["side"] = gaitkin::side_name(c.side);
  d["start_frame"] = c.start_frame;
  d["end_frame"] = c.end_frame;
  for (const auto& [name, member] : gaitkin::spatiotemporal_parameters()) d[name] = c.*member;
  return d;
}

py::dict side_parameters(const gaitkin::SpatiotemporalSide& s, const std::string& marker) {
  py::dict d;
  py::list cycles;
  for (const gaitkin::SpatiotemporalCycle& c : s.cycles) cycles.append(cycle_parameters(c));
  d["cycles"] = cycles;
  py::dict mean = cycle_parameters(s.mean);
  mean.attr("pop")("start_frame");
  mean.attr("pop")("end_frame");
  d["mean"] = mean;
  d["foot_marker"] = marker;
  return d;
}

// A table given as a path (a gaitkin CSV, a Vicon Nexus CSV export, a C3D's points) or as a
// mapping of names to 1-D arrays or (n, 3) arrays (`LKneeAngles` -> LKneeAngles_X/_Y/_Z: what
// plugin_gait() returns).
gaitkin::Table table_from(py::handle h, const char* what) {
  if (py::isinstance<py::str>(h) || py::hasattr(h, "__fspath__")) {
    const std::string path = path_of(h);
    require_file(path);
    const gaitkin::io::TrialFormat f = gaitkin::io::format_from_path(path);
    if (f == gaitkin::io::TrialFormat::C3d)
      return gaitkin::table_from_trial(gaitkin::io::read_c3d(path));
    if (f == gaitkin::io::TrialFormat::Csv) return gaitkin::io::read_csv_table(path);
    throw gaitkin::InvalidArgument(std::string(what) + ": '" + path +
                                   "': expected a .csv or .c3d file, or a mapping of arrays");
  }
  if (!py::hasattr(h, "items"))
    throw gaitkin::InvalidArgument(std::string(what) +
                                   ": expected a path or a mapping of names to arrays");
  gaitkin::Table t;
  for (auto item : h.attr("items")()) {
    const py::tuple kv = item.cast<py::tuple>();
    const std::string name = py::cast<std::string>(kv[0]);
    const std::string where = std::string(what) + "['" + name + "']";
    const Array a = as_array(kv[1], where.c_str());
    if (a.ndim() == 1) {
      t.add_column(name, std::vector<double>(a.data(), a.data() + a.shape(0)));
    } else if (a.ndim() == 2 && a.shape(1) == 3) {
      for (py::ssize_t x = 0; x < 3; ++x) {
        std::vector<double> v(static_cast<std::size_t>(a.shape(0)));
        for (py::ssize_t f = 0; f < a.shape(0); ++f) v[static_cast<std::size_t>(f)] = *a.data(f, x);
        t.add_column(name + "_" + static_cast<char>('X' + x), std::move(v));
      }
    } else {
      throw gaitkin::InvalidArgument(where + ": expected a 1-D or an (n, 3) array");
    }
  }
  return t;
}

py::array array_of(const std::vector<double>& v) { return py::array_t<double>(v.size(), v.data()); }

}  // namespace

PYBIND11_MODULE(_gaitkin, m) {
  m.doc() = "gaitkin's C++ library (the gaitkin package wraps this module; see help(gaitkin))";
  m.attr("__version__") = gaitkin::version_string();

  // gaitkin::FormatError -> gaitkin.FormatError (a ValueError); InvalidArgument -> ValueError;
  // IoError -> OSError; every other gaitkin::Error -> RuntimeError.
  static py::exception<gaitkin::FormatError> format_error(m, "FormatError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const gaitkin::FormatError& e) {
      format_error(e.what());
    } catch (const gaitkin::InvalidArgument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const gaitkin::IoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const gaitkin::Error& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });

  // ---- Trial -------------------------------------------------------------------------------
  py::class_<PyTrial>(m, "Trial", "A trial: points over frames, events, analog data, parameters.")
      .def(py::init([](py::object labels, py::object positions, py::object rate, int first_frame) {
             PyTrial t;
             t.trial.first_frame = first_frame;
             if (labels.is_none() && positions.is_none()) {
               if (!rate.is_none()) t.trial.rate = py::cast<double>(rate);
               return t;
             }
             if (labels.is_none() || positions.is_none() || rate.is_none())
               throw gaitkin::InvalidArgument(
                   "Trial: give labels, positions and rate together (or none of them)");
             const auto names = py::cast<std::vector<std::string>>(labels);
             const Array p = as_array(positions, "positions");
             if (p.ndim() != 3 || p.shape(2) != 3 ||
                 p.shape(1) != static_cast<py::ssize_t>(names.size()))
               throw gaitkin::InvalidArgument(
                   gaitkin::detail::concat("positions: expected an array of shape (frames, ",
                                           names.size(), ", 3) for ", names.size(), " labels"));
             for (const std::string& n : names)
               t.trial.add_point(n, gaitkin::PointKind::Marker,
                                 static_cast<std::size_t>(p.shape(0)));
             t.trial.positions.assign(p.data(), p.data() + p.size());
             t.trial.rate = py::cast<double>(rate);
             t.trial.validate();
             return t;
           }),
           py::arg("labels") = py::none(), py::arg("positions") = py::none(),
           py::arg("rate") = py::none(), py::arg("first_frame") = 1,
           "a trial of markers from labels, a (frames, points, 3) array (mm, NaN for gaps; "
           "copied) and the frame rate; Trial() is an empty trial")
      .def(
          "copy",
          [](const PyTrial& t) {
            return PyTrial{t.trial, 0};
          },
          "an independent copy (its arrays do not view this trial's)")
      .def_property_readonly(
          "labels", [](const PyTrial& t) { return t.trial.labels; }, "point labels, as stored")
      .def_property_readonly(
          "kinds",
          [](const PyTrial& t) {
            std::vector<std::string> k;
            for (gaitkin::PointKind p : t.trial.kinds) k.push_back(kind_name(p));
            return k;
          },
          "point kinds: marker, angle, force, moment, power, scalar, reaction, model_output")
      .def_property(
          "rate", [](const PyTrial& t) { return t.trial.rate; },
          [](PyTrial& t, double r) { t.trial.rate = r; }, "frames per second")
      .def_property(
          "first_frame", [](const PyTrial& t) { return t.trial.first_frame; },
          [](PyTrial& t, int f) { t.trial.first_frame = f; }, "number of the first frame")
      .def_property_readonly("frame_count", [](const PyTrial& t) { return t.trial.frame_count(); })
      .def_property_readonly("point_count", [](const PyTrial& t) { return t.trial.point_count(); })
      .def_property_readonly(
          "positions",
          [](py::object self) {
            PyTrial& t = self.cast<PyTrial&>();
            const auto n = static_cast<py::ssize_t>(t.trial.point_count());
            const auto f = static_cast<py::ssize_t>(t.trial.frame_count());
            const auto d = static_cast<py::ssize_t>(sizeof(double));
            return view_of(self, {f, n, 3}, {3 * n * d, 3 * d, d}, t.trial.positions.data());
          },
          "(frames, points, 3) float64 view of the positions (mm), NaN for gaps; writing "
          "through it changes the trial")
      .def(
          "marker",
          [](py::object self, const std::string& name) {
            PyTrial& t = self.cast<PyTrial&>();
            const std::size_t p = t.trial.index_of(name);
            const auto n = static_cast<py::ssize_t>(t.trial.point_count());
            const auto d = static_cast<py::ssize_t>(sizeof(double));
            return view_of(self, {static_cast<py::ssize_t>(t.trial.frame_count()), 3},
                           {3 * n * d, d}, t.trial.positions.data() + 3 * p);
          },
          py::arg("name"),
          "(frames, 3) view of one point, by label (with or without the subject prefix)")
      .def(
          "add_point",
          [](PyTrial& t, const std::string& label, const std::string& kind) {
            refuse_if_viewed(t, "add_point");
            return t.trial.add_point(label, kind_from_name(kind), t.trial.frame_count(), "");
          },
          py::arg("label"), py::arg("kind") = "marker",
          "adds a point (NaN in every frame) and returns its index; refused (BufferError) while "
          "numpy views of the trial exist, since the positions move")
      .def_property_readonly(
          "events",
          [](const PyTrial& t) {
            py::list out;
            for (const gaitkin::Event& e : t.trial.events) {
              py::dict d;
              d["context"] = e.context;
              d["label"] = e.label;
              d["time"] = e.time_s;
              d["frame"] = e.time_s * t.trial.rate + 1.0;
              d["description"] = e.description;
              d["subject"] = e.subject;
              d["icon_id"] = e.icon_id;
              out.append(d);
            }
            return out;
          },
          "the stored events: dicts of context, label, time (s, frame 1 at 0), frame, ...")
      .def_property_readonly(
          "analog",
          [](py::object self) {
            PyTrial& t = self.cast<PyTrial&>();
            const gaitkin::AnalogData& a = t.trial.analog;
            py::dict d;
            d["rate"] = a.rate;
            d["labels"] = a.labels;
            d["units"] = a.units;
            const auto rows = static_cast<py::ssize_t>(a.samples.rows());
            const auto el = static_cast<py::ssize_t>(sizeof(double));
            // Eigen stores samples x channels column by column.
            d["samples"] = view_of(self, {rows, static_cast<py::ssize_t>(a.samples.cols())},
                                   {el, rows * el}, const_cast<double*>(a.samples.data()));
            return d;
          },
          "analog data: rate, labels, units and samples as a (samples, channels) view")
      .def_property_readonly(
          "parameters",
          [](const PyTrial& t) {
            py::dict groups;
            for (const gaitkin::ParameterGroup& g : t.trial.parameters.groups) {
              py::dict params;
              for (const gaitkin::Parameter& p : g.parameters)
                params[py::str(p.name)] = parameter_value(p);
              groups[py::str(g.name)] =
                  py::module_::import("types").attr("MappingProxyType")(params);
            }
            return py::module_::import("types").attr("MappingProxyType")(groups);
          },
          "read-only mapping of parameter groups to {name: value}")
      .def_property_readonly("_exports", [](const PyTrial& t) { return t.exports; });

  m.def(
      "read_trial",
      [](const std::string& path) {
        require_file(path);
        PyTrial t;
        {
          py::gil_scoped_release release;
          t.trial = gaitkin::io::read_trial(path);
        }
        return t;
      },
      py::arg("path"), "reads a trial: .c3d, .trc, .csv (gaitkin or Vicon Nexus export)");
  m.def(
      "write_trial",
      [](const PyTrial& t, const std::string& path) {
        gaitkin::io::write_trial(t.trial, path, "gaitkin (Python)");
      },
      py::arg("trial"), py::arg("path"), "writes a trial: .c3d, .trc or .csv, by the extension");

  // ---- subjects and Plug-in-Gait ------------------------------------------------------------
  m.def(
      "read_subject",
      [](py::handle path) {
        const gaitkin::SubjectMeasurements s = measurements_from(path, nullptr);
        return std::map<std::string, double>(s.all().begin(), s.all().end());
      },
      py::arg("path"), "a subject's measurements from a .vsk, gaitkin JSON or C3D file");
  m.def(
      "subject_from_trial",
      [](const PyTrial& t) {
        const gaitkin::SubjectMeasurements s = measurements_from(py::none(), &t.trial);
        return std::map<std::string, double>(s.all().begin(), s.all().end());
      },
      py::arg("trial"), "the measurements a C3D's PROCESSING group holds");
  m.def(
      "static_calibration",
      [](const PyTrial& st, py::handle subject, const std::string& prefix) {
        const gaitkin::PigModel model(measurements_from(subject, &st.trial));
        const gaitkin::PigStaticCalibration c =
            gaitkin::pig_static_calibration(model, st.trial, prefix);
        py::dict d;
        d["LeftStaticPlantFlex"] = c.static_plant_flex[0];
        d["RightStaticPlantFlex"] = c.static_plant_flex[1];
        d["LeftStaticRotOff"] = c.static_rot_off[0];
        d["RightStaticRotOff"] = c.static_rot_off[1];
        d["frames_used"] = py::make_tuple(c.frames_used[0], c.frames_used[1]);
        d["pelvis_travel_mm"] = c.pelvis_travel_mm;
        return d;
      },
      py::arg("static"), py::arg("subject") = py::none(), py::arg("prefix") = "",
      "Plug-in-Gait's static calibration (StaticPlantFlex, StaticRotOff per side, radians)");
  m.def(
      "plugin_gait",
      [](const PyTrial& t, py::handle subject, py::object static_trial, const std::string& body,
         bool segments, bool static_foot, const std::string& prefix, bool kinetics,
         py::object plate_feet, const std::string& grf_window) {
        std::vector<gaitkin::ForcePlate> plates;
        if (kinetics) {
          plates = gaitkin::io::read_force_plates(t.trial);
          if (plates.empty())
            throw gaitkin::InvalidArgument(
                "kinetics=True needs force plates; the trial has none (no FORCE_PLATFORM "
                "group, or USED = 0)");
        }
        gaitkin::SubjectMeasurements s = measurements_from(subject, &t.trial);
        if (!static_trial.is_none()) {
          const PyTrial& st = static_trial.cast<const PyTrial&>();
          s = gaitkin::pig_static_calibration(gaitkin::PigModel(s), st.trial, prefix).applied_to(s);
        }
        if (body != "lower" && body != "full")
          throw gaitkin::InvalidArgument("body: expected 'lower' or 'full', got '" + body + "'");
        const gaitkin::PigModel model(s);
        gaitkin::PigTrialOptions o;
        o.body = body == "full" ? gaitkin::PigBody::Full : gaitkin::PigBody::Lower;
        o.segments = segments;
        o.subject_prefix = prefix;
        if (static_foot) o.foot = gaitkin::PigFoot::Static;
        o.keep_frames = kinetics;  // the kinetics reuse the frames
        gaitkin::PigKineticsOptions ko;
        ko.trial = o;
        if (grf_window == "contact")
          ko.window = gaitkin::GrfWindow::Contact;
        else if (grf_window != "nexus")
          throw gaitkin::InvalidArgument("grf_window: expected 'nexus' or 'contact', got '" +
                                         grf_window + "'");
        if (!plate_feet.is_none())
          for (const std::string& f : py::cast<std::vector<std::string>>(plate_feet))
            ko.contacts.feet.push_back(gaitkin::plate_foot_from_string(f));
        if (ko.contacts.feet.size() > plates.size())
          throw gaitkin::InvalidArgument(
              gaitkin::detail::concat("plate_feet: ", ko.contacts.feet.size(),
                                      " settings for the trial's ", plates.size(), " plates"));
        gaitkin::PigTrialResult r;
        gaitkin::PigKineticsResult k;
        {
          py::gil_scoped_release release;
          r = gaitkin::pig_run_trial(model, t.trial, o);
          if (kinetics) {
            k = gaitkin::pig_run_kinetics(model, t.trial, plates, ko, &r);
          }
        }
        // The kinetics as more (frames, 3) arrays, and the plate contacts found.
        const auto add_kinetics = [&](py::dict& d) {
          if (!kinetics) return;
          py::dict kd = table_to_dict(k.table);
          kd.attr("pop")("frame");
          kd.attr("pop")("time");
          d.attr("update")(kd);
          py::list contacts;
          for (const gaitkin::PlateContact& c : k.contacts) {
            py::dict cd;
            cd["plate"] = c.plate;
            cd["side"] = c.side ? py::object(py::str(gaitkin::side_name(*c.side))) : py::none();
            cd["first_frame"] = t.trial.frame_number(c.first);
            cd["last_frame"] = t.trial.frame_number(c.last);
            cd["valid"] = c.valid;
            cd["reason"] = c.reason;
            contacts.append(cd);
          }
          d["contacts"] = contacts;
          d["body_mass_kg"] = k.body_mass_kg;
        };
        py::dict out;
        if (!segments) {
          out = table_to_dict(r.table);
          add_kinetics(out);
          return out;
        }
        // Segments: <SEG> -> dict of rotation (helical, deg), origin, size arrays.
        gaitkin::Table rest = r.table;
        const std::size_t cut = gaitkin::pig_column_names(o.body).size();
        rest.names.resize(cut);
        rest.columns.resize(cut);
        out = table_to_dict(rest);
        const std::size_t n = r.table.row_count();
        py::dict segs;
        std::size_t c = cut;
        for (int g = 0; g < gaitkin::pig_segment_count(o.body); ++g) {
          py::dict seg;
          for (const char* part : {"rotation", "origin", "size"}) {
            py::array_t<double> a({n, std::size_t{3}});
            auto v = a.mutable_unchecked<2>();
            for (std::size_t f = 0; f < n; ++f)
              for (std::size_t x = 0; x < 3; ++x) v(f, x) = r.table.columns[c + x][f];
            seg[part] = a;
            c += 3;
          }
          segs[py::str(gaitkin::kPigSegmentNames[g])] = seg;
        }
        out["segments"] = segs;
        add_kinetics(out);
        return out;
      },
      py::arg("trial"), py::arg("subject") = py::none(), py::arg("static") = py::none(),
      py::arg("body") = "lower", py::arg("segments") = false, py::arg("static_foot") = false,
      py::arg("prefix") = "", py::arg("kinetics") = false, py::arg("plate_feet") = py::none(),
      py::arg("grf_window") = "nexus",
      "Plug-in-Gait (Vicon Nexus 2.6.1) of a trial: a dict of Vicon's output names "
      "('LKneeAngles', deg; 'LHJC', mm) to (frames, 3) arrays, with 'frame' and 'time'; with "
      "kinetics=True (force plates needed) also the kinetics ('LKneeMoment', N.mm/kg; "
      "'LGroundReactionForce', N/kg; ...), 'contacts' and 'body_mass_kg'; plate_feet: per "
      "plate 'auto', 'left', 'right' or 'invalid' (Nexus's setting), grf_window 'nexus' or "
      "'contact'");

  // ---- events and cycles ------------------------------------------------------------------------
  m.def(
      "gait_events",
      [](const PyTrial& t, const std::string& source) {
        if (source == "stored") return events_to_list(gaitkin::gait_events_from_trial(t.trial));
        if (source == "markers") return events_to_list(gaitkin::detect_gait_events(t.trial).events);
        throw gaitkin::InvalidArgument(
            "source: expected 'stored' (the trial's foot strikes and "
            "offs) or 'markers' (detected), got '" +
            source + "'");
      },
      py::arg("trial"), py::arg("source") = "stored",
      "gait events as dicts of side ('Left'/'Right'), type ('Foot Strike'/'Foot Off'), frame "
      "(file frame, fractional), source");
  m.def(
      "gait_cycles",
      [](py::handle events, const std::string& side) {
        const gaitkin::Side sd =
            side == "Left" || side == "L"
                ? gaitkin::Side::Left
                : (side == "Right" || side == "R"
                       ? gaitkin::Side::Right
                       : throw gaitkin::InvalidArgument("side: expected 'Left' or 'Right', got '" +
                                                        side + "'"));
        py::list out;
        for (const gaitkin::GaitCycle& c : gaitkin::gait_cycles(events_from_list(events), sd)) {
          py::dict d;
          d["side"] = gaitkin::side_name(c.side);
          d["start_frame"] = c.start_frame;
          d["end_frame"] = c.end_frame;
          d["foot_off_frame"] = c.foot_off_frame;
          d["opposite_foot_off_frame"] = c.opposite_foot_off_frame;
          d["opposite_foot_strike_frame"] = c.opposite_foot_strike_frame;
          out.append(d);
        }
        return out;
      },
      py::arg("events"), py::arg("side"),
      "one side's gait cycles (foot strike to foot strike) from events");
  m.def(
      "normalise_to_cycle",
      [](py::handle y, double first_frame, py::dict cycle, std::size_t points) {
        const Array a = as_array(y, "y");
        const auto v = as_vector(a, "y");
        gaitkin::GaitCycle c;
        c.start_frame = py::cast<double>(cycle["start_frame"]);
        c.end_frame = py::cast<double>(cycle["end_frame"]);
        const std::vector<double> out =
            gaitkin::normalise_to_cycle(std::vector<double>(v.data(), v.data() + v.size()),
                                        static_cast<int>(first_frame), c, points);
        return py::array_t<double>(out.size(), out.data());
      },
      py::arg("y"), py::arg("first_frame"), py::arg("cycle"), py::arg("points") = 101,
      "a per-frame signal (y[i] at frame first_frame + i) on `points` points of a cycle, 0 to "
      "100 %");

  // ---- rotations ------------------------------------------------------------------------------
  m.def("euler_angles", &euler_angles_py, py::arg("R"), py::arg("seq") = "YXZ",
        "intrinsic Euler angles (radians) of rotations R of shape (..., 3, 3): shape (..., 3)");
  m.def("rotation_from_euler", &rotation_from_euler_py, py::arg("angles"), py::arg("seq") = "YXZ",
        "rotations (..., 3, 3) of intrinsic Euler angles (radians) of shape (..., 3)");

  // ---- statistics ------------------------------------------------------------------------------
  m.def(
      "pearson",
      [](py::handle x, py::handle y, double confidence) {
        const Pair p = pair_of(x, y);
        return estimate(gaitkin::stats::pearson(as_vector(p.x, "reference"), as_vector(p.y, "test"),
                                                confidence));
      },
      py::arg("reference"), py::arg("test"), py::arg("confidence") = 0.95,
      "Pearson's r with its Fisher-z interval: {'value', 'lo', 'hi'}");
  m.def(
      "ccc",
      [](py::handle x, py::handle y, double confidence) {
        const Pair p = pair_of(x, y);
        return estimate(
            gaitkin::stats::ccc(as_vector(p.x, "reference"), as_vector(p.y, "test"), confidence));
      },
      py::arg("reference"), py::arg("test"), py::arg("confidence") = 0.95,
      "Lin's concordance correlation coefficient with its z-transform interval");
  m.def(
      "icc",
      [](py::handle x, py::handle y, const std::string& kind, double confidence) {
        const Pair p = pair_of(x, y);
        const gaitkin::stats::TwoWayAnova a = gaitkin::stats::two_way_anova(
            gaitkin::stats::paired_table(as_vector(p.x, "reference"), as_vector(p.y, "test")));
        if (kind == "agreement") return estimate(gaitkin::stats::icc_agreement(a, confidence));
        if (kind == "consistency") return estimate(gaitkin::stats::icc_consistency(a, confidence));
        throw gaitkin::InvalidArgument(
            "kind: expected 'agreement' (ICC(A,1)) or 'consistency' "
            "(ICC(C,1)), got '" +
            kind + "'");
      },
      py::arg("reference"), py::arg("test"), py::arg("kind") = "agreement",
      py::arg("confidence") = 0.95,
      "ICC(A,1) or ICC(C,1) (McGraw and Wong 1996) with its interval");
  m.def(
      "rmse",
      [](py::handle x, py::handle y) {
        const Pair p = pair_of(x, y);
        return gaitkin::stats::rmse(as_vector(p.x, "reference"), as_vector(p.y, "test"));
      },
      py::arg("reference"), py::arg("test"), "root-mean-square difference of the complete pairs");
  m.def(
      "bland_altman",
      [](py::handle x, py::handle y, double confidence) {
        const Pair p = pair_of(x, y);
        const gaitkin::stats::BlandAltman b = gaitkin::stats::bland_altman(
            as_vector(p.x, "reference"), as_vector(p.y, "test"), confidence);
        py::dict d;
        d["bias"] = b.bias;
        d["sd"] = b.sd;
        d["loa_lo"] = b.loa_lo;
        d["loa_hi"] = b.loa_hi;
        return d;
      },
      py::arg("reference"), py::arg("test"), py::arg("confidence") = 0.95,
      "Bland and Altman's bias, SD and limits of agreement (test - reference)");

  // ---- signals ---------------------------------------------------------------------------------
  m.def(
      "butter",
      [](int N, double Wn, const std::string& btype, const std::string& output,
         py::object fs) -> py::object {
        // scipy.signal.butter: Wn in half-cycles per sample, or in Hz with fs.
        const double rate = fs.is_none() ? 2.0 : py::cast<double>(fs);
        const gaitkin::FilterType type = filter_type(btype);
        if (output == "ba") {
          const gaitkin::TransferFunction tf = gaitkin::butterworth(N, Wn, rate, type);
          return py::make_tuple(py::array_t<double>(tf.b.size(), tf.b.data()),
                                py::array_t<double>(tf.a.size(), tf.a.data()));
        }
        if (output == "sos") {
          const gaitkin::SecondOrderSections s = gaitkin::butterworth_sos(N, Wn, rate, type);
          py::array_t<double> a({s.sections.size(), std::size_t{6}});
          auto v = a.mutable_unchecked<2>();
          for (std::size_t i = 0; i < s.sections.size(); ++i)
            for (std::size_t k = 0; k < 6; ++k) v(i, k) = s.sections[i][k];
          return std::move(a);
        }
        throw gaitkin::InvalidArgument("output: expected 'ba' or 'sos', got '" + output + "'");
      },
      py::arg("N"), py::arg("Wn"), py::arg("btype") = "low", py::arg("output") = "ba",
      py::arg("fs") = py::none(), "a Butterworth filter, as scipy.signal.butter (low or high)");
  m.def(
      "filtfilt",
      [](py::handle b, py::handle a, py::handle x, int axis, py::handle padlen) {
        gaitkin::TransferFunction tf;
        const Array ba = as_array(b, "b"), aa = as_array(a, "a");
        const auto bv = as_vector(ba, "b");
        const auto av = as_vector(aa, "a");
        tf.b.assign(bv.data(), bv.data() + bv.size());
        tf.a.assign(av.data(), av.data() + av.size());
        const long pad = padlen_of(padlen);
        return along_axis(x, axis, [&](const std::vector<double>& line) {
          return gaitkin::filtfilt(tf, line, pad);
        });
      },
      py::arg("b"), py::arg("a"), py::arg("x"), py::arg("axis") = -1,
      py::arg("padlen") = py::none(),
      "zero-phase filtering, as scipy.signal.filtfilt (odd padding)");
  m.def(
      "sosfiltfilt",
      [](py::handle sos, py::handle x, int axis, py::handle padlen) {
        const Array s = as_array(sos, "sos");
        if (s.ndim() != 2 || s.shape(1) != 6)
          throw gaitkin::InvalidArgument("sos: expected an array of shape (n_sections, 6)");
        gaitkin::SecondOrderSections sections;
        for (py::ssize_t i = 0; i < s.shape(0); ++i) {
          std::array<double, 6> row{};
          for (int k = 0; k < 6; ++k) row[static_cast<std::size_t>(k)] = *s.data(i, k);
          sections.sections.push_back(row);
        }
        const long pad = padlen_of(padlen);
        return along_axis(x, axis, [&](const std::vector<double>& line) {
          return gaitkin::sosfiltfilt(sections, line, pad);
        });
      },
      py::arg("sos"), py::arg("x"), py::arg("axis") = -1, py::arg("padlen") = py::none(),
      "zero-phase filtering by second-order sections, as scipy.signal.sosfiltfilt");
  // ---- gap filling and resampling ---------------------------------------------------------------
  m.def(
      "fill_gaps",
      [](PyTrial& t, std::size_t max_gap, std::size_t context, const std::string& boundary,
         bool inplace) {
        gaitkin::SplineFillOptions o;
        o.max_gap_frames = max_gap;
        o.context_frames = context;
        o.boundary = boundary_of(boundary);
        py::list report;
        auto run = [&](gaitkin::Trial& target) {
          gaitkin::GapFillReport r;
          {
            py::gil_scoped_release release;
            r = gaitkin::spline_fill_gaps(target, o);
          }
          for (const gaitkin::MarkerFillReport& mr : r.markers)
            report.append(marker_fill_report(mr));
        };
        if (inplace) {
          run(t.trial);  // values only: the buffer the views see does not move
          return py::make_tuple(py::none(), report);
        }
        PyTrial out{t.trial, 0};
        run(out.trial);
        return py::make_tuple(std::move(out), report);
      },
      py::arg("trial"), py::arg("max_gap") = 10, py::arg("context") = 10,
      py::arg("boundary") = "not-a-knot", py::arg("inplace") = false,
      "fills marker gaps of up to max_gap frames with a cubic spline through `context` valid "
      "samples each side (never at the trial's ends): (filled trial, report), or (None, report) "
      "with inplace=True");
  m.def(
      "rigid_fill",
      [](PyTrial& t, const std::string& target, const std::vector<std::string>& donors,
         py::object max_gap, bool inplace) {
        gaitkin::RigidFillOptions o;
        if (!max_gap.is_none()) o.max_gap_frames = py::cast<std::size_t>(max_gap);
        if (inplace) {
          const gaitkin::MarkerFillReport r = gaitkin::rigid_fill(t.trial, target, donors, o);
          return py::make_tuple(py::none(), marker_fill_report(r));
        }
        PyTrial out{t.trial, 0};
        const gaitkin::MarkerFillReport r = gaitkin::rigid_fill(out.trial, target, donors, o);
        return py::make_tuple(std::move(out), marker_fill_report(r));
      },
      py::arg("trial"), py::arg("target"), py::arg("donors"), py::arg("max_gap") = py::none(),
      py::arg("inplace") = false,
      "fills the gaps of marker `target` from three or more `donors` of the same segment "
      "(rigid-body fill): (filled trial, report), or (None, report) with inplace=True");
  m.def(
      "resample",
      [](py::handle t, py::handle y, py::handle times, const std::string& boundary) {
        return array_of(gaitkin::resample(as_std_vector(t, "t"), as_std_vector(y, "y"),
                                          as_std_vector(times, "times"), boundary_of(boundary)));
      },
      py::arg("t"), py::arg("y"), py::arg("times"), py::arg("boundary") = "not-a-knot",
      "cubic-spline resampling of (t, y) at `times`; NaN samples split the data into runs and "
      "a gap is never bridged (NaN there)");

  // ---- spatiotemporal parameters
  // ------------------------------------------------------------------
  m.def(
      "spatiotemporal",
      [](const PyTrial& t, py::object events) {
        // As `gaitkin cycles`: the stored events, or detected ones when the trial stores none.
        std::vector<gaitkin::GaitEvent> ev;
        const char* source = "given";
        if (!events.is_none()) {
          ev = events_from_list(events);
        } else {
          ev = gaitkin::gait_events_from_trial(t.trial);
          source = "stored";
          if (ev.empty()) {
            ev = gaitkin::detect_gait_events(t.trial).events;
            source = "detected";
          }
        }
        const gaitkin::Spatiotemporal s = gaitkin::spatiotemporal(t.trial, ev);
        py::dict d;
        d["events"] = source;
        d["Left"] = side_parameters(s.left, s.left_marker);
        d["Right"] = side_parameters(s.right, s.right_marker);
        d["progression"] = py::array_t<double>(3, s.progression.data());
        return d;
      },
      py::arg("trial"), py::arg("events") = py::none(),
      "spatiotemporal parameters per side and cycle (mm, s, %, steps/min) from `events` "
      "(gait_events()), or as `gaitkin cycles` from the trial's stored events, or detected ones "
      "when it stores none; 'events' says which");

  // ---- tables --------------------------------------------------------------------------------
  m.def(
      "compare_tables",
      [](py::handle reference, py::handle test, py::object columns, std::size_t resample,
         double offset, double confidence) {
        gaitkin::AgreementOptions o;
        if (!columns.is_none()) o.columns = py::cast<std::vector<std::string>>(columns);
        o.resample = resample;
        o.offset_s = offset;
        o.confidence = confidence;
        const gaitkin::Table r = table_from(reference, "reference");
        const gaitkin::Table s = table_from(test, "test");
        std::vector<gaitkin::AgreementRow> rows;
        {
          py::gil_scoped_release release;
          rows = gaitkin::compare_tables(r, s, o);
        }
        py::list out;
        for (const gaitkin::AgreementRow& row : rows) {
          py::dict d;
          d["column"] = row.column;
          d["n"] = row.stats.n;
          d["pearson"] = estimate(row.stats.pearson);
          d["ccc"] = estimate(row.stats.ccc);
          d["icc_agreement"] = estimate(row.stats.icc_agreement);
          d["icc_consistency"] = estimate(row.stats.icc_consistency);
          d["rmse"] = row.stats.rmse;
          py::dict ba;
          ba["bias"] = row.stats.bland_altman.bias;
          ba["sd"] = row.stats.bland_altman.sd;
          ba["loa_lo"] = row.stats.bland_altman.loa_lo;
          ba["loa_hi"] = row.stats.bland_altman.loa_hi;
          d["bland_altman"] = ba;
          d["time"] = array_of(row.time);
          d["reference"] = array_of(row.reference);
          d["test"] = array_of(row.test);
          out.append(d);
        }
        return out;
      },
      py::arg("reference"), py::arg("test"), py::arg("columns") = py::none(),
      py::arg("resample") = 0, py::arg("offset") = 0.0, py::arg("confidence") = 0.95,
      "column-by-column agreement of two tables (paths or mappings such as plugin_gait()'s), as "
      "`gaitkin agree`: a list of dicts of column, n, pearson, ccc, icc_agreement, "
      "icc_consistency, rmse, bland_altman, and the paired series");

#ifdef GAITKIN_PYTHON_GOM
  py::module_ gom = m.def_submodule("gom", "global optimisation over chain models");
  bind_gom(gom);
#endif
  py::module_ kinect = m.def_submodule("kinect", "Kinect v2 recordings: IR tracking, skeleton");
  bind_kinect(kinect);
}
