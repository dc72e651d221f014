// rpd._core, first half: the module, the exception hierarchy, and the data of the pipeline's
// first stages: traces (as NumPy arrays), BO sequences, filtering, segmenters, demonstrations.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/operators.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "framework/analysis/evaluation.h"
#include "framework/analysis/filter.h"
#include "framework/analysis/segmenter.h"
#include "framework/core/error.h"
#include "framework/core/yaml_archive.h"
#include "framework/demo/demonstrator.h"
#include "framework/demo/generate.h"
#include "framework/demo/operator_profile.h"
#include "framework/robot/robot_model.h"
#include "framework/trace/bo_kind.h"
#include "framework/trace/bo_sequence.h"
#include "framework/trace/bo_sequence_io.h"
#include "framework/trace/trace.h"
#include "framework/trace/trace_io.h"
#include "framework/world/scenario.h"
#include "python/src/bindings.h"

namespace py = pybind11;

namespace rpd::python {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- traces as arrays

// The value of one of TraceColumns(kFull)'s columns of a sample (label: the BO index, group: the
// index; NaN when absent).
double BaseColumn(const trace::TraceSample& s, const std::string& c) {
  if (c == "t") return s.t;
  if (c.rfind("bowl_", 0) == 0 && c != "bowl_grip") {
    static const std::vector<std::string> kBowl = {"bowl_x",  "bowl_y",  "bowl_z",
                                                   "bowl_rx", "bowl_ry", "bowl_rz"};
    for (size_t i = 0; i < kBowl.size(); ++i) {
      if (c == kBowl[i]) return s.bowl[i];
    }
  }
  if (c == "bowl_grip") return s.bowl_grip;
  if (c == "tcp_x") return s.p_WT.x();
  if (c == "tcp_y") return s.p_WT.y();
  if (c == "tcp_z") return s.p_WT.z();
  if (c == "tcp_qw") return s.q_WT[0];
  if (c == "tcp_qx") return s.q_WT[1];
  if (c == "tcp_qy") return s.q_WT[2];
  if (c == "tcp_qz") return s.q_WT[3];
  if (c == "grip_width") return s.grip_width;
  if (c == "grip_counts") return s.grip_counts;
  if (c == "label") return s.label ? trace::BoIndex(*s.label) : kNaN;
  if (c == "group") return s.group ? *s.group : kNaN;
  RPD_DEMAND(false, "unknown trace column " + c);
}

void SetBaseColumn(trace::TraceSample& s, const std::string& c, double v, size_t row) {
  static const std::vector<std::string> kBowl = {"bowl_x",  "bowl_y",  "bowl_z",
                                                 "bowl_rx", "bowl_ry", "bowl_rz"};
  for (size_t i = 0; i < kBowl.size(); ++i) {
    if (c == kBowl[i]) {
      s.bowl[i] = v;
      return;
    }
  }
  const auto whole = [&](const char* what, double lo, double hi) {
    if (std::isnan(v)) return false;
    if (v != std::floor(v) || v < lo || v > hi) {
      throw DataError(fmt::format("Trace.from_numpy: row {}, column {}: expected {} or NaN; got {}",
                                  row, c, what, v));
    }
    return true;
  };
  if (c == "t")
    s.t = v;
  else if (c == "bowl_grip")
    s.bowl_grip = v;
  else if (c == "tcp_x")
    s.p_WT.x() = v;
  else if (c == "tcp_y")
    s.p_WT.y() = v;
  else if (c == "tcp_z")
    s.p_WT.z() = v;
  else if (c == "tcp_qw")
    s.q_WT[0] = v;
  else if (c == "tcp_qx")
    s.q_WT[1] = v;
  else if (c == "tcp_qy")
    s.q_WT[2] = v;
  else if (c == "tcp_qz")
    s.q_WT[3] = v;
  else if (c == "grip_width")
    s.grip_width = v;
  else if (c == "grip_counts")
    s.grip_counts = v;
  else if (c == "label") {
    if (whole("a BO index 0..4", 0, trace::kNumBoKinds - 1)) {
      s.label = trace::BoFromIndex(static_cast<int>(v));
    }
  } else if (c == "group") {
    if (whole("a group index >= 0", 0, 1e9)) s.group = static_cast<int>(v);
  } else {
    RPD_DEMAND(false, "unknown trace column " + c);
  }
}

py::array_t<double> TraceToNumpy(const trace::Trace& t) {
  const std::vector<std::string>& base = trace::TraceColumns(t.form);
  const size_t joints = t.joint_names.size(), poses = 7 * t.object_names.size();
  const size_t cols = base.size() + joints + poses;
  py::array_t<double> a({t.samples.size(), cols});
  auto r = a.mutable_unchecked<2>();
  for (size_t i = 0; i < t.samples.size(); ++i) {
    const trace::TraceSample& s = t.samples[i];
    size_t j = 0;
    for (const std::string& c : base) r(i, j++) = BaseColumn(s, c);
    for (size_t k = 0; k < joints; ++k) {
      r(i, j++) = k < s.joint_positions.size() ? s.joint_positions[k] : kNaN;
    }
    for (size_t k = 0; k < poses; ++k) {
      r(i, j++) = k < s.object_poses.size() ? s.object_poses[k] : kNaN;
    }
  }
  return a;
}

trace::Trace TraceFromNumpy(const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
                            const std::string& form, const std::vector<std::string>& joint_names,
                            const std::vector<std::string>& object_names,
                            const trace::TraceMetadata& metadata) {
  trace::Trace t;
  if (form == "full") {
    t.form = trace::TraceForm::kFull;
  } else if (form == "minimal") {
    t.form = trace::TraceForm::kMinimal;
  } else {
    throw ConfigError(
        fmt::format("Trace.from_numpy: form: expected one of [full, minimal]; got '{}'", form));
  }
  t.joint_names = joint_names;
  t.object_names = object_names;
  t.metadata = metadata;
  const std::vector<std::string> columns = trace::TraceColumnsOf(t);
  if (a.ndim() != 2 || static_cast<size_t>(a.shape(1)) != columns.size()) {
    throw DataError(fmt::format(
        "Trace.from_numpy: expected an array of shape (samples, {}) with the columns [{}]; got "
        "shape ({})",
        columns.size(), fmt::join(columns, ", "),
        fmt::join(std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()), ", ")));
  }
  const std::vector<std::string>& base = trace::TraceColumns(t.form);
  auto r = a.unchecked<2>();
  t.samples.resize(static_cast<size_t>(a.shape(0)));
  for (size_t i = 0; i < t.samples.size(); ++i) {
    trace::TraceSample& s = t.samples[i];
    size_t j = 0;
    for (const std::string& c : base) SetBaseColumn(s, c, r(i, j++), i);
    s.joint_positions.resize(joint_names.size());
    for (double& q : s.joint_positions) q = r(i, j++);
    s.object_poses.resize(7 * object_names.size());
    for (double& p : s.object_poses) p = r(i, j++);
  }
  // the trace file's rules (finite values, time strictly increasing, ...), with its messages:
  // "numpy array:LINE: ..." names row LINE - 2 (line 1 is the header)
  trace::ParseTraceCsv(trace::FormatTraceCsv(t), "numpy array");
  return t;
}

std::string FormName(trace::TraceForm f) {
  return f == trace::TraceForm::kFull ? "full" : "minimal";
}

std::string BoKindName(trace::BoKind k) { return std::string(trace::BoName(k)); }
trace::BoKind BoKindFromName(const std::string& name) {
  const auto k = trace::ParseBoKind(name);
  if (!k) {
    throw ConfigError(fmt::format("BO kind: expected one of [{}]; got '{}'",
                                  fmt::join(trace::BoNames(), ", "), name));
  }
  return *k;
}

// ---- filtered traces

const std::vector<std::string>& FilteredColumns() {
  static const std::vector<std::string> kColumns = {
      "sample", "t",      "tcp_x",      "tcp_y",       "tcp_z",      "tcp_qw", "tcp_qx",
      "tcp_qy", "tcp_qz", "grip_width", "grip_counts", "grip_event", "label",  "group"};
  return kColumns;
}

py::array_t<double> FilteredToNumpy(const analysis::FilteredTrace& f) {
  py::array_t<double> a({f.vectors.size(), FilteredColumns().size()});
  auto r = a.mutable_unchecked<2>();
  for (size_t i = 0; i < f.vectors.size(); ++i) {
    const analysis::FilteredVector& v = f.vectors[i];
    const double row[] = {static_cast<double>(v.sample),
                          v.t,
                          v.p_WT.x(),
                          v.p_WT.y(),
                          v.p_WT.z(),
                          v.q_WT[0],
                          v.q_WT[1],
                          v.q_WT[2],
                          v.q_WT[3],
                          v.grip_width,
                          v.grip_counts,
                          static_cast<double>(v.grip_event),
                          v.label ? trace::BoIndex(*v.label) : kNaN,
                          v.group ? *v.group : kNaN};
    for (size_t j = 0; j < FilteredColumns().size(); ++j) r(i, j) = row[j];
  }
  return a;
}

// the Python-side configs are checked as a config file would be: written and read back strictly
template <class T>
T Checked(const T& value, const char* what) {
  return core::LoadYamlString<T>(core::SaveYamlString(value), what);
}

// rpd's errors as their Python exceptions (set by BindErrors; also used outside pybind11's
// dispatcher, by SegmentFast): sets the Python error for an rpd::Error, else leaves none set
using Translator = void (*)(std::exception_ptr);
Translator& ErrorTranslator() {
  static Translator translator = nullptr;
  return translator;
}

void BindErrors(py::module_& m) {
  static py::exception<Error> error(m, "Error");
  error.doc() =
      "Base of every error rpd raises for bad input (rpd::Error); the message names "
      "the file, line, column or key, what was expected and what was found.";
  static py::exception<ConfigError> config(m, "ConfigError", error.ptr());
  static py::exception<ParseError> parse(m, "ParseError", error.ptr());
  static py::exception<DataError> data(m, "DataError", error.ptr());
  static py::exception<IoError> io(m, "IoError", error.ptr());
  config.doc() = "A config value or argument is wrong (rpd::ConfigError).";
  parse.doc() = "A file does not follow its format's syntax (rpd::ParseError).";
  data.doc() = "Data that parse but make no sense (rpd::DataError).";
  io.doc() = "A file cannot be opened, read or written (rpd::IoError).";
  // the most derived class first
  ErrorTranslator() = [](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ConfigError& e) {
      PyErr_SetString(config.ptr(), e.what());
    } catch (const ParseError& e) {
      PyErr_SetString(parse.ptr(), e.what());
    } catch (const DataError& e) {
      PyErr_SetString(data.ptr(), e.what());
    } catch (const IoError& e) {
      PyErr_SetString(io.ptr(), e.what());
    } catch (const Error& e) {
      PyErr_SetString(error.ptr(), e.what());
    }
  };
  py::register_exception_translator(Translator{ErrorTranslator()});
}

// rpd.segment without pybind11's generic dispatcher (bench/python/segment_overhead.py: its
// per-call argument vectors, overload loop and keyword handling were most of the binding's ~1.1
// us). Arguments as def() would take them: model, filtered, trace=None, by position or keyword;
// the same TypeErrors for missing, unexpected or wrongly typed ones, rpd's errors as their
// Python exceptions.
analysis::SegmentationResult SegmentCall(const analysis::SegmenterModel& model,
                                         const analysis::FilteredTrace& filtered,
                                         const trace::Trace* original) {
  analysis::SegmentationResult r = analysis::Segment(
      model, filtered, original ? analysis::ContextOf(*original) : analysis::SegmentContext{});
  if (original) trace::SetTraceOrigin(*original, "", &r.bos);
  return r;
}

template <class T>
const T& ArgumentAs(PyObject* object, const char* name, const char* type) {
  try {
    return py::cast<const T&>(py::handle(object));
  } catch (const py::cast_error&) {
    throw py::type_error(fmt::format("segment(): argument '{}' must be rpd.{}, not {}", name, type,
                                     Py_TYPE(object)->tp_name));
  }
}

PyObject* SegmentFast(PyObject*, PyObject* const* args, Py_ssize_t nargs, PyObject* kwnames) {
  static constexpr const char* kNames[3] = {"model", "filtered", "trace"};
  try {
    PyObject* slot[3] = {nullptr, nullptr, nullptr};
    if (nargs > 3) {
      throw py::type_error(
          fmt::format("segment() takes from 2 to 3 positional arguments but {} were given", nargs));
    }
    for (Py_ssize_t i = 0; i < nargs; ++i) slot[i] = args[i];
    const Py_ssize_t nkw = kwnames ? PyTuple_GET_SIZE(kwnames) : 0;
    for (Py_ssize_t k = 0; k < nkw; ++k) {
      PyObject* name = PyTuple_GET_ITEM(kwnames, k);
      int index = -1;
      for (int i = 0; i < 3; ++i) {
        if (PyUnicode_CompareWithASCIIString(name, kNames[i]) == 0) index = i;
      }
      if (index < 0) {
        throw py::type_error(fmt::format("segment() got an unexpected keyword argument '{}'",
                                         py::str(name).cast<std::string>()));
      }
      if (slot[index]) {
        throw py::type_error(
            fmt::format("segment() got multiple values for argument '{}'", kNames[index]));
      }
      slot[index] = args[nargs + k];
    }
    for (int i = 0; i < 2; ++i) {
      if (!slot[i]) {
        throw py::type_error(
            fmt::format("segment() missing required argument '{}' (pos {})", kNames[i], i + 1));
      }
    }
    const auto& model = ArgumentAs<analysis::SegmenterModel>(slot[0], "model", "SegmenterModel");
    const auto& filtered =
        ArgumentAs<analysis::FilteredTrace>(slot[1], "filtered", "FilteredTrace");
    const trace::Trace* original = slot[2] && slot[2] != Py_None
                                       ? &ArgumentAs<trace::Trace>(slot[2], "trace", "Trace")
                                       : nullptr;
    return py::cast(SegmentCall(model, filtered, original)).release().ptr();
  } catch (py::error_already_set& e) {
    e.restore();
  } catch (const py::builtin_exception& e) {
    e.set_error();
  } catch (...) {
    if (ErrorTranslator()) ErrorTranslator()(std::current_exception());
    if (!PyErr_Occurred()) {
      try {
        throw;
      } catch (const std::exception& e) {
        PyErr_SetString(PyExc_RuntimeError, e.what());
      } catch (...) {
        PyErr_SetString(PyExc_RuntimeError, "segment(): unknown C++ exception");
      }
    }
  }
  return nullptr;
}

}  // namespace

const robot::RobotModel& CachedRobot(const std::string& path) {
  static std::map<std::string, robot::RobotModel> cache;  // under the GIL
  const std::string resolved = demo::ResolveDataPath(path);
  auto it = cache.find(resolved);
  if (it == cache.end()) it = cache.emplace(resolved, robot::LoadRobotModel(resolved)).first;
  return it->second;
}

void BindData(py::module_& m) {
  BindErrors(m);

  // ---- traces
  m.def("bo_kinds", &trace::BoNames,
        "The five BO kinds in identifier order: transfer, approach, depart, grip, ungrip (a "
        "label's value in a trace array is its index here).");

  py::class_<trace::TraceMetadata>(m, "TraceMetadata", "The JSON sidecar of a trace file.")
      .def(py::init<>())
      .def_readwrite("scenario", &trace::TraceMetadata::scenario)
      .def_readwrite("seed", &trace::TraceMetadata::seed)
      .def_readwrite("profile", &trace::TraceMetadata::profile)
      .def_readwrite("robot", &trace::TraceMetadata::robot)
      .def_readwrite("sample_rate_hz", &trace::TraceMetadata::sample_rate_hz)
      .def_readwrite("setpoint_rate_hz", &trace::TraceMetadata::setpoint_rate_hz)
      .def_readwrite("versions", &trace::TraceMetadata::versions)
      .def_property(
          "extra_json", [](const trace::TraceMetadata& md) { return md.extra.dump(); },
          [](trace::TraceMetadata& md, const std::string& text) {
            nlohmann::json j;
            try {
              j = nlohmann::json::parse(text);
            } catch (const nlohmann::json::exception& e) {
              throw ParseError(fmt::format("TraceMetadata.extra_json: {}", e.what()));
            }
            if (!j.is_object()) {
              throw DataError("TraceMetadata.extra_json: expected a JSON object; got " +
                              std::string(j.type_name()));
            }
            md.extra = j;
          },
          "Every further sidecar field, as JSON text of an object.")
      .def(py::self == py::self);

  py::class_<trace::Trace>(m, "Trace",
                           "A demonstration trace: samples (one per recording period) and the "
                           "sidecar. to_numpy() / Trace.from_numpy() convert it to and from a "
                           "float64 array with the columns `columns`.")
      .def_property_readonly(
          "form", [](const trace::Trace& t) { return FormName(t.form); },
          "'full' (19 columns) or 'minimal' (what the seed's hardware records)")
      .def_readwrite("metadata", &trace::Trace::metadata)
      .def_readonly("joint_names", &trace::Trace::joint_names)
      .def_readonly("object_names", &trace::Trace::object_names)
      .def_property_readonly("columns", &trace::TraceColumnsOf,
                             "The column names of to_numpy(), as in the trace file.")
      .def("__len__", [](const trace::Trace& t) { return t.samples.size(); })
      .def("has_labels", &trace::Trace::HasLabels, "True when every sample has a BO label.")
      .def(
          "labels",
          [](const trace::Trace& t) {
            std::vector<std::optional<std::string>> out;
            for (const auto& s : t.samples) {
              out.push_back(s.label ? std::optional(BoKindName(*s.label)) : std::nullopt);
            }
            return out;
          },
          "The BO label of each sample (None where absent).")
      .def("to_numpy", &TraceToNumpy,
           "An array of shape (samples, len(columns)): label as the BO index (bo_kinds()), group "
           "as a number, NaN where a value is absent.")
      .def_static("from_numpy", &TraceFromNumpy, py::arg("array"), py::arg("form") = "full",
                  py::arg("joint_names") = std::vector<std::string>{},
                  py::arg("object_names") = std::vector<std::string>{},
                  py::arg("metadata") = trace::TraceMetadata{},
                  "A trace from an array with the columns of `form` plus q_JOINT per joint name "
                  "and obj_NAME_x..qz per object name. Checked as a trace file is (DataError "
                  "'numpy array:LINE: ...' names row LINE - 2).")
      .def(py::self == py::self);

  m.def("read_trace", &trace::ReadTrace, py::arg("path"),
        "Reads a trace CSV and its JSON sidecar (strict: ParseError / DataError 'FILE:LINE: ...', "
        "IoError).");
  m.def("write_trace", &trace::WriteTrace, py::arg("trace"), py::arg("path"),
        "Writes a trace CSV and its sidecar, each atomically.");

  // ---- BO sequences
  py::class_<trace::DemoBo>(m, "DemoBo", "One instantiated basic operation (the seed's Figure 8).")
      .def(py::init<>())
      .def_property(
          "kind", [](const trace::DemoBo& b) { return BoKindName(b.kind); },
          [](trace::DemoBo& b, const std::string& k) { b.kind = BoKindFromName(k); })
      .def_readwrite("p_start", &trace::DemoBo::p_start_W, "TCP at the start, metres")
      .def_readwrite("p_end", &trace::DemoBo::p_end_W, "TCP at the end, metres")
      .def_readwrite("yaw", &trace::DemoBo::yaw)
      .def_readwrite("grip_width", &trace::DemoBo::grip_width)
      .def_readwrite("grip_counts", &trace::DemoBo::grip_counts)
      .def_readwrite("first_sample", &trace::DemoBo::first_sample)
      .def_readwrite("last_sample", &trace::DemoBo::last_sample)
      .def_readwrite("first_vector", &trace::DemoBo::first_vector)
      .def_readwrite("last_vector", &trace::DemoBo::last_vector)
      .def_readwrite("group", &trace::DemoBo::group)
      .def("__str__", &trace::FormatBo)
      .def("__repr__", [](const trace::DemoBo& b) { return "<DemoBo " + trace::FormatBo(b) + ">"; })
      .def(py::self == py::self);

  py::class_<trace::BoSequence>(m, "BoSequence",
                                "A demonstration's BO sequence and where it came from (the value "
                                "the analysis hands to the induction).")
      .def(py::init<>())
      .def_readwrite("bos", &trace::BoSequence::bos)
      .def_readwrite("source", &trace::BoSequence::source)
      .def_readwrite("trace", &trace::BoSequence::trace)
      .def_readwrite("scenario", &trace::BoSequence::scenario)
      .def_readwrite("sample_rate_hz", &trace::BoSequence::sample_rate_hz)
      .def("from_segmenter", &trace::BoSequence::FromSegmenter)
      .def("__len__", [](const trace::BoSequence& s) { return s.bos.size(); })
      .def(
          "format", [](const trace::BoSequence& s) { return trace::FormatBoSequence(s.bos); },
          "The seed's Figure 8 text, one BO a line.")
      .def(py::self == py::self);
  m.def("read_bos", &trace::ReadBoSequence, py::arg("path"), "Reads a BO-sequence file (strict).");
  m.def("write_bos", &trace::WriteBoSequence, py::arg("sequence"), py::arg("path"),
        "Writes a BO-sequence file atomically.");

  // ---- filtering
  py::class_<analysis::FilterOptions>(m, "FilterOptions",
                                      "Settings of filter_trace (the seed's Figure 7).")
      .def(py::init([](double zero, double angle, double step, double grip,
                       std::optional<double> smooth) {
             analysis::FilterOptions o;
             o.zero_threshold_m = zero;
             o.redundant_angle_rad = angle;
             o.max_step_m = step;
             o.grip_event_threshold_counts = grip;
             o.smooth_lambda = smooth;
             return o;
           }),
           py::kw_only(), py::arg("zero_threshold_m") = 0.002, py::arg("redundant_angle_rad") = 0.2,
           py::arg("max_step_m") = 0.025, py::arg("grip_event_threshold_counts") = 20.0,
           py::arg("smooth_lambda") = py::none())
      .def_readwrite("zero_threshold_m", &analysis::FilterOptions::zero_threshold_m)
      .def_readwrite("redundant_angle_rad", &analysis::FilterOptions::redundant_angle_rad)
      .def_readwrite("max_step_m", &analysis::FilterOptions::max_step_m)
      .def_readwrite("grip_event_threshold_counts",
                     &analysis::FilterOptions::grip_event_threshold_counts)
      .def_readwrite("smooth_lambda", &analysis::FilterOptions::smooth_lambda);

  py::class_<analysis::FilteredTrace>(m, "FilteredTrace",
                                      "The kept vectors of a filtered trace, in time order.")
      .def("__len__", [](const analysis::FilteredTrace& f) { return f.vectors.size(); })
      .def_readonly("raw_sample_count", &analysis::FilteredTrace::raw_sample_count)
      .def("has_labels", &analysis::FilteredTrace::HasLabels)
      .def_property_readonly_static("columns", [](const py::object&) { return FilteredColumns(); })
      .def("to_numpy", &FilteredToNumpy,
           "An array of shape (vectors, len(FilteredTrace.columns)): the raw sample index, time, "
           "TCP pose, gripper, grip_event (+1 close, -1 open, 0), label and group (NaN: none).");
  m.def(
      "filter_trace",
      [](const trace::Trace& t, const std::optional<analysis::FilterOptions>& options) {
        return analysis::FilterTrace(t, options.value_or(analysis::FilterOptions{}));
      },
      py::arg("trace"), py::arg("options") = py::none(),
      "Removes standstills and redundant vectors (ConfigError for an option out of range).");

  // ---- segmenters
  py::class_<analysis::SegmenterConfig>(
      m, "SegmenterConfig",
      "Options of every segmenter kind (`rpd list segmenters` says which apply to which kind).")
      .def(py::init([](const std::string& kind, const py::kwargs& kwargs) {
             analysis::SegmenterConfig c;
             c.kind = kind;
             py::object self = py::cast(c);
             for (const auto& [key, value] : kwargs) {
               const std::string k = py::cast<std::string>(key);
               if (!py::hasattr(self, k.c_str()) || k.rfind("_", 0) == 0) {
                 throw ConfigError(fmt::format("SegmenterConfig: unknown option '{}'", k));
               }
               self.attr(k.c_str()) = value;
             }
             return self.cast<analysis::SegmenterConfig>();
           }),
           py::arg("kind") = "tdnn",
           "SegmenterConfig(kind='tdnn', **options): any field below as a keyword.")
      .def_readwrite("kind", &analysis::SegmenterConfig::kind)
      .def_readwrite("filter", &analysis::SegmenterConfig::filter)
      .def_readwrite("epochs_scale", &analysis::SegmenterConfig::epochs_scale)
      .def_readwrite("optimizer", &analysis::SegmenterConfig::optimizer)
      .def_readwrite("learning_rate", &analysis::SegmenterConfig::learning_rate)
      .def_readwrite("momentum", &analysis::SegmenterConfig::momentum)
      .def_readwrite("seed", &analysis::SegmenterConfig::seed)
      .def_readwrite("hidden", &analysis::SegmenterConfig::hidden)
      .def_readwrite("delays", &analysis::SegmenterConfig::delays)
      .def_readwrite("epochs", &analysis::SegmenterConfig::epochs)
      .def_readwrite("min_run", &analysis::SegmenterConfig::min_run)
      .def_readwrite("switch_penalty", &analysis::SegmenterConfig::switch_penalty)
      .def_readwrite("vicinity_m", &analysis::SegmenterConfig::vicinity_m)
      .def_readwrite("vertical_ratio", &analysis::SegmenterConfig::vertical_ratio)
      .def("to_yaml", [](const analysis::SegmenterConfig& c) { return core::SaveYamlString(c); });
  m.def(
      "segmenter_kinds",
      [] {
        std::vector<std::string> names;
        for (const auto& info : analysis::SegmenterRegistry()) names.push_back(info.name);
        return names;
      },
      "Every segmenter kind, in the registry's order.");

  py::class_<analysis::SegmenterModel>(m, "SegmenterModel",
                                       "A segmenter ready to run (config, scaling, nets).")
      .def_readonly("config", &analysis::SegmenterModel::config)
      .def_property_readonly("kind",
                             [](const analysis::SegmenterModel& s) { return s.config.kind; })
      .def("save", &analysis::SaveSegmenterModel, py::arg("path"), "Writes the model file (JSON).")
      .def("to_json", &analysis::FormatSegmenterModel);
  m.def(
      "train_segmenter",
      [](const analysis::SegmenterConfig& config,
         const std::vector<analysis::FilteredTrace>& training) {
        const analysis::SegmenterConfig checked = Checked(config, "SegmenterConfig");
        py::gil_scoped_release release;
        return analysis::TrainSegmenter(checked, training);
      },
      py::arg("config"), py::arg("training"),
      "Trains `config.kind` on labelled filtered traces (the untrained kinds keep the config). "
      "The config is checked as a config file is (ConfigError naming the key).");
  m.def("load_segmenter", &analysis::LoadSegmenterModel, py::arg("path"),
        "Reads a model file (`rpd train`'s output).");

  py::class_<analysis::SegmentationResult>(m, "SegmentationResult",
                                           "The outcome of segment(): a value, also when it fails.")
      .def_readonly("ok", &analysis::SegmentationResult::ok)
      .def_readonly("reason", &analysis::SegmentationResult::reason)
      .def_property_readonly(
          "labels",
          [](const analysis::SegmentationResult& r) {
            std::vector<std::string> out;
            for (auto k : r.labels) out.push_back(BoKindName(k));
            return out;
          },
          "The BO of each filtered vector.")
      .def_readonly("activations", &analysis::SegmentationResult::activations,
                    "N x 5 activations of the TDNN kinds (columns in bo_kinds() order); empty "
                    "otherwise.")
      .def_readonly("bos", &analysis::SegmentationResult::bos,
                    "The BO sequence the induction takes (source 'segmenter KIND').");
  static PyMethodDef segment_def = {
      "segment", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(&SegmentFast)),
      METH_FASTCALL | METH_KEYWORDS,
      "segment(model, filtered, trace=None)\n--\n\n"
      "Segments a filtered trace. `trace` (the raw trace it came from) gives the foa segmenter "
      "its object positions and the sequence its scenario and rate."};
  py::object module_name = m.attr("__name__");
  PyObject* segment_function = PyCFunction_NewEx(&segment_def, nullptr, module_name.ptr());
  if (!segment_function) throw py::error_already_set();
  m.attr("segment") = py::reinterpret_steal<py::object>(segment_function);
  const auto segment = &SegmentCall;
  m.def(
      "_time_segment_cpp",
      [segment](const analysis::SegmenterModel& model, const analysis::FilteredTrace& filtered,
                int repeats) {
        // bench/python: the same call timed inside C++, for the binding's overhead
        std::vector<double> seconds;
        py::gil_scoped_release release;
        for (int i = 0; i < repeats; ++i) {
          const auto start = std::chrono::steady_clock::now();
          {
            // the result is destroyed inside the timed region, as the Python caller's is
            const analysis::SegmentationResult r = segment(model, filtered, nullptr);
            RPD_DEMAND(r.labels.size() == filtered.vectors.size() || !r.ok, "segment");
          }
          const auto end = std::chrono::steady_clock::now();
          seconds.push_back(std::chrono::duration<double>(end - start).count());
        }
        return seconds;
      },
      py::arg("model"), py::arg("filtered"), py::arg("repeats"),
      "Benchmark helper: seconds of each of `repeats` calls of segment() timed in C++.");

  // ---- demonstrations
  py::class_<demo::GenerateReport>(m, "GenerateReport")
      .def_readonly("written", &demo::GenerateReport::written, "CSV paths, in index order")
      .def_readonly("failures", &demo::GenerateReport::failures,
                    "'index i (seed s): reason' of failed demonstrations")
      .def_readonly("simulated_time", &demo::GenerateReport::simulated_time);
  m.def(
      "generate",
      [](const std::string& scenario, int count, std::uint64_t seed, const std::string& out_dir,
         const std::string& profile, double rate_hz, const std::string& robot, bool record_state) {
        demo::GenerateOptions o;
        o.scenario = scenario;
        o.count = count;
        o.seed = seed;
        o.out_dir = out_dir;
        o.profile = profile;
        o.robot = robot;
        o.config.sample_rate_hz = rate_hz;
        o.config.record_state = record_state;
        o.progress = false;
        py::gil_scoped_release release;
        return demo::GenerateTraces(o);
      },
      py::arg("scenario"), py::arg("count"), py::arg("seed"), py::arg("out_dir"), py::kw_only(),
      py::arg("profile") = "novice", py::arg("rate_hz") = 10.0,
      py::arg("robot") = "robots/puma260/puma260.urdf", py::arg("record_state") = true,
      "`rpd generate`: demonstrations 0..count-1 of batch `seed` on the simulated PUMA, written "
      "as OUT_DIR/SCENARIO_iiii.csv + .json.");

  py::class_<demo::Demonstration>(m, "Demonstration", "One demonstration (rpd::demo).")
      .def_readonly("ok", &demo::Demonstration::ok)
      .def_readonly("reason", &demo::Demonstration::reason)
      .def_readonly("trace", &demo::Demonstration::trace)
      .def_readonly("simulated_time", &demo::Demonstration::simulated_time);
  m.def(
      "demonstrate",
      [](const std::string& scenario, std::uint64_t seed, const std::string& profile,
         double rate_hz, const std::string& robot) {
        const world::Scenario s = world::LoadScenario(demo::ResolveScenarioPath(scenario));
        const demo::OperatorProfile p = demo::LoadOperatorProfile(profile);
        const robot::RobotModel& r = CachedRobot(robot);
        demo::DemonstratorConfig config;
        config.sample_rate_hz = rate_hz;
        py::gil_scoped_release release;
        return demo::GenerateDemonstration(s, r, p, seed, config);
      },
      py::arg("scenario"), py::arg("seed"), py::kw_only(), py::arg("profile") = "novice",
      py::arg("rate_hz") = 10.0, py::arg("robot") = "robots/puma260/puma260.urdf",
      "One demonstration in memory (no files): the trace with its labels, or ok=False and why.");
  m.def("data_root", &demo::DataRoot,
        "Where scenario names and robots/ resolve: $RPD_DATA_DIR, else the source tree.");
}

}  // namespace rpd::python

PYBIND11_MODULE(_core, m) {
  m.doc() =
      "rpd's C++ stages (the extension module of the Python package rpd; import rpd, not this).";
  rpd::python::BindData(m);
  rpd::python::BindPipeline(m);
}
