// What the extension's translation units share (gaitkin_python.cpp: trials, subjects,
// Plug-in-Gait, signals, statistics; gom.cpp: gaitkin.gom; kinect.cpp: gaitkin.kinect): the
// trial as Python holds it, its zero-copy views, and the conversions of arrays, paths, subjects
// and tables. docs/python.md states the conventions.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cerrno>
#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "gaitkin/error.hpp"
#include "gaitkin/io/subject_file.hpp"
#include "gaitkin/subject.hpp"
#include "gaitkin/table.hpp"
#include "gaitkin/trial.hpp"

namespace gaitkin_python {

namespace py = pybind11;

// ---- the trial and its views -------------------------------------------------------------

// A trial as Python holds it: the C++ Trial and the number of numpy arrays that view its
// buffers. Anything that could reallocate a viewed buffer refuses while views exist
// (BufferError, as bytearray does), so a view never reads freed memory.
struct PyTrial {
  gaitkin::Trial trial;
  std::size_t exports = 0;
};

// A numpy array over `data` whose base keeps `owner` (a PyTrial) alive and counted.
inline py::array view_of(py::object owner, std::vector<py::ssize_t> shape,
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

inline void refuse_if_viewed(const PyTrial& t, const char* what) {
  if (t.exports > 0)
    throw py::buffer_error(std::string(what) + ": the trial's data are viewed by " +
                           std::to_string(t.exports) +
                           " numpy array(s); delete them (or take copies) first");
}

// ---- paths -----------------------------------------------------------------------------------

// A str or an os.PathLike as a path string.
inline std::string path_of(py::handle p) {
  return py::str(py::module_::import("os").attr("fspath")(p));
}

// A file path the readers are given: a missing file is FileNotFoundError, as Python's open().
inline void require_file(const std::string& path) {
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

inline Array as_array(py::handle h, const char* what) {
  if (!py::isinstance<py::array>(h) && !py::isinstance<py::sequence>(h))
    throw gaitkin::InvalidArgument(std::string(what) + ": expected an array of numbers");
  return Array::ensure(h);
}

inline Eigen::Map<const Eigen::VectorXd> as_vector(const Array& a, const char* what) {
  if (a.ndim() != 1)
    throw gaitkin::InvalidArgument(
        gaitkin::detail::concat(what, ": expected a 1-D array, got ", a.ndim(), " dimensions"));
  return Eigen::Map<const Eigen::VectorXd>(a.data(), a.shape(0));
}

// A 1-D array of numbers as a std::vector (the library's signal functions take those).
inline std::vector<double> as_std_vector(py::handle h, const char* what) {
  const Array a = as_array(h, what);
  const auto v = as_vector(a, what);
  return std::vector<double>(v.data(), v.data() + v.size());
}

// ---- subjects ------------------------------------------------------------------------------

// A subject given as a path (.vsk, .json, .c3d), a mapping of measurements, or None (the
// measurements `trial` holds in its PROCESSING group).
inline gaitkin::SubjectMeasurements measurements_from(py::handle subject,
                                                      const gaitkin::Trial* trial) {
  if (subject.is_none()) {
    if (!trial) throw gaitkin::InvalidArgument("subject: expected a file or a mapping");
    gaitkin::SubjectMeasurements m = gaitkin::subject_from_parameters(trial->parameters);
    if (m.empty())
      throw gaitkin::InvalidArgument(
          "the trial holds no subject measurements (no PROCESSING group): give subject=");
    return m;
  }
  if (py::isinstance<py::str>(subject) || py::hasattr(subject, "__fspath__")) {
    const std::string path = path_of(subject);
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

// ---- tables out ------------------------------------------------------------------------------

// A table of `frame`, `time` and X/Y/Z column triples (`LKneeAngles_X` ...) as a dict of
// `frame` and `time` arrays and one (frames, 3) array per triple, named without the suffix.
inline py::dict table_to_dict(const gaitkin::Table& t) {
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

// Registered by gom.cpp and kinect.cpp on the module's submodules.
void bind_gom(py::module_& gom);
void bind_kinect(py::module_& kinect);

}  // namespace gaitkin_python
