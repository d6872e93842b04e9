#pragma once
/// @file
/// Versions of selfmodel and of the libraries it was built against, saved with every run.
#include <map>
#include <string>

namespace selfmodel {

/// selfmodel's version string, e.g. "0.1.0".
std::string version();
/// The git revision the library was configured from ("<12 hex>[-dirty]" or "unknown").
std::string git_revision();
/// The results revision: 16 hex digits of a SHA-256 over the library's sources, the shipped
/// robots and the build rules, computed at build time (cmake/source_hash.cmake). Two builds
/// with the same revision compute the same results from the same config; the sweep stores it
/// with every cell and reruns cells of another revision on resume.
std::string results_revision();
/// Name → version of selfmodel, the compiler, Bullet, Eigen, urdfdom, yaml-cpp, spdlog, fmt and
/// nlohmann-json, plus the build type and whether btScalar is double.
std::map<std::string, std::string> library_versions();

}  // namespace selfmodel
