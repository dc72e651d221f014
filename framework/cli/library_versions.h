#pragma once

#include "framework/core/provenance.h"

namespace rpd::cli {

/// Core provenance plus the versions of every library rpd links: the six of the design card
/// (Eigen, SUNDIALS, Simbody, urdfdom, NLopt, SuiteSparse) and yaml-cpp, spdlog, fmt, SQLite,
/// CLI11, nlohmann_json. One entry per name.
core::Provenance FullProvenance();

}  // namespace rpd::cli
