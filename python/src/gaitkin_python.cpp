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

#include "gaitkin/io/c3d.hpp"
#include "gaitkin/io/subject_file.hpp"
#include "gaitkin/io/trial_io.hpp"
#include "gaitkin/pig.hpp"
#include "gaitkin/rotation.hpp"
#include "gaitkin/signal/cycles.hpp"
#include "gaitkin/signal/events.hpp"
#include "gaitkin/signal/filter.hpp"
#include "gaitkin/stats/measures.hpp"
#include "gaitkin/subject.hpp"
#include "gaitkin/version.hpp"

namespace py = pybind11;

namespace {

// ---- the trial and its views -------------------------------------------------------------

// A trial as Python holds it: the C++ Trial and the number of numpy arrays that view its
// buffers. Anything that could reallocate a viewed buffer refuses while views exist
// (BufferError, as bytearray does), so a view never reads freed memory.
struct PyTrial {
  gaitkin::Trial trial;
  std::size_t exports = 0;
};

// A numpy array over `data` whose base keeps `owner` (a PyTrial) alive and counted.
py::array view_of(py::object owner, std::vector<py::ssize_t> shape,
                  std::vector<py::ssize_t> strides, double* data) {
  PyTrial& t = owner.cast<PyTrial&>();
  ++t.exports;
  auto* keep = new py::object(std::move(owner));
  py::capsule base(keep, [](void* p) {
    auto* o = static_cast<py::object*>(p);
    --o->cast<PyTrial&>().exports;
    delete o;
  });
  static double empty = 0;  // numpy allocates for a null pointer; an empty view points here
  return py::array(py::dtype::of<double>(), std::move(shape), std::move(strides),
                   data ? data : &empty, base);
}

void refuse_if_viewed(const PyTrial& t, const char* what) {
  if (t.exports > 0)
    throw py::buffer_error(std::string(what) + ": the trial's data are viewed by " +
                           std::to_string(t.exports) +
                           " numpy array(s); delete them (or take copies) first");
}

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

// A file path the readers are given: a missing file is FileNotFoundError, as Python's open().
void require_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    errno = ENOENT;
    PyErr_SetFromErrnoWithFilename(PyExc_FileNotFoundError, path.c_str());
    throw py::error_already_set();
  }
}

// ---- arrays in ---------------------------------------------------------------------------

// A float64 array, C-contiguous (converted when it is not: a copy, cheap next to the work).
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

Array as_array(py::handle h, const char* what) {
  if (!py::isinstance<py::array>(h) && !py::isinstance<py::sequence>(h))
    throw gaitkin::InvalidArgument(std::string(what) + ": expected an array of numbers");
  return Array::ensure(h);
}

Eigen::Map<const Eigen::VectorXd> as_vector(const Array& a, const char* what) {
  if (a.ndim() != 1)
    throw gaitkin::InvalidArgument(
        gaitkin::detail::concat(what, ": expected a 1-D array, got ", a.ndim(), " dimensions"));
  return Eigen::Map<const Eigen::VectorXd>(a.data(), a.shape(0));
}

// ---- Plug-in-Gait --------------------------------------------------------------------------

gaitkin::SubjectMeasurements measurements_from(py::handle subject, const gaitkin::Trial* trial) {
  if (subject.is_none()) {
    if (!trial) throw gaitkin::InvalidArgument("subject: expected a file or a mapping");
    gaitkin::SubjectMeasurements m = gaitkin::subject_from_parameters(trial->parameters);
    if (m.empty())
      throw gaitkin::InvalidArgument(
          "the trial holds no subject measurements (no PROCESSING group): give subject=");
    return m;
  }
  if (py::isinstance<py::str>(subject) || py::hasattr(subject, "__fspath__")) {
    const std::string path = py::str(py::module_::import("os").attr("fspath")(subject));
    require_file(path);
    return gaitkin::io::read_subject(path);
  }
  if (py::isinstance<py::dict>(subject) || py::hasattr(subject, "items")) {
    gaitkin::SubjectMeasurements m;
    for (auto item : subject.attr("items")())
      m.set(py::cast<std::string>(item.cast<py::tuple>()[0]),
            py::cast<double>(item.cast<py::tuple>()[1]));
    return m;
  }
  throw gaitkin::InvalidArgument(
      "subject: expected a path (.vsk, .json, .c3d), a mapping of measurements, or None");
}

py::dict table_to_dict(const gaitkin::Table& t) {
  py::dict out;
  const std::size_t n = t.row_count();
  out["frame"] = py::array_t<double>(n, t.columns[0].data());
  out["time"] = py::array_t<double>(n, t.columns[1].data());
  for (std::size_t c = 2; c + 2 < t.column_count(); c += 3) {
    const std::string& name = t.names[c];
    const std::size_t cut = name.rfind('_');
    py::array_t<double> a({n, std::size_t{3}});
    auto v = a.mutable_unchecked<2>();
    for (std::size_t f = 0; f < n; ++f)
      for (std::size_t x = 0; x < 3; ++x) v(f, x) = t.columns[c + x][f];
    out[py::str(name.substr(0, cut))] = a;
  }
  return out;
}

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
      .def(py::init<>())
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
         bool segments, bool static_foot, const std::string& prefix) {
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
        gaitkin::PigTrialResult r;
        {
          py::gil_scoped_release release;
          r = gaitkin::pig_run_trial(model, t.trial, o);
        }
        py::dict out;
        if (!segments) return table_to_dict(r.table);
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
        return out;
      },
      py::arg("trial"), py::arg("subject") = py::none(), py::arg("static") = py::none(),
      py::arg("body") = "lower", py::arg("segments") = false, py::arg("static_foot") = false,
      py::arg("prefix") = "",
      "Plug-in-Gait (Vicon Nexus 2.6.1) of a trial: a dict of Vicon's output names "
      "('LKneeAngles', deg; 'LHJC', mm) to (frames, 3) arrays, with 'frame' and 'time'");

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
}
