#include "selfmodel/core/version.hpp"

#include <fmt/core.h>
#include <spdlog/version.h>

#include <Eigen/Core>
#include <LinearMath/btScalar.h>
#include <nlohmann/json.hpp>

#include "selfmodel/build_info.hpp"

namespace selfmodel {

std::string version() { return SELFMODEL_VERSION_STRING; }

// git_revision() is generated at build time (cmake/git_revision.cmake).

std::map<std::string, std::string> library_versions() {
  std::map<std::string, std::string> v;
  v["selfmodel"] = SELFMODEL_VERSION_STRING;
  v["git_revision"] = git_revision();
  v["results_revision"] = results_revision();
  v["build_type"] = SELFMODEL_BUILD_TYPE;
  v["compiler"] = SELFMODEL_COMPILER;
  v["bullet"] = std::string(SELFMODEL_BULLET_PC_VERSION) + " (btGetVersion " + std::to_string(btGetVersion()) + ")";
  v["bullet_double_precision"] = sizeof(btScalar) == 8 ? "true" : "false";
  v["eigen"] = fmt::format("{}.{}.{}", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION);
  v["urdfdom"] = SELFMODEL_URDFDOM_VERSION;
  v["yaml-cpp"] = SELFMODEL_YAMLCPP_VERSION;
  v["spdlog"] = fmt::format("{}.{}.{}", SPDLOG_VER_MAJOR, SPDLOG_VER_MINOR, SPDLOG_VER_PATCH);
  v["fmt"] = std::to_string(FMT_VERSION);
  v["nlohmann_json"] = fmt::format("{}.{}.{}", NLOHMANN_JSON_VERSION_MAJOR,
                                   NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH);
  return v;
}

}  // namespace selfmodel
