#pragma once

// The two halves of the extension module rpd._core (python/README.md): module.cc binds the data
// (errors, traces, BO sequences, filtering, segmenters, demonstrations), pipeline.cc the stages
// after them (worlds and scenarios, the dialog and its oracles, the induction, execution,
// experiments). Only stage headers that do not include Simbody are used.

#include <string>

#include <pybind11/pybind11.h>

#include "framework/robot/robot_model.h"

namespace rpd::python {

void BindData(pybind11::module_& m);
void BindPipeline(pybind11::module_& m);

/// The robot model of a URDF path (resolved by demo::ResolveDataPath), loaded once per process.
/// Call with the GIL held.
const robot::RobotModel& CachedRobot(const std::string& path);

}  // namespace rpd::python
