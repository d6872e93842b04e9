# Every dependency is a Debian 12 package (see scripts/install-deps.sh).
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Bullet in double precision, as PyBullet; the float64 variant is only reachable through pkg-config.
pkg_check_modules(SELFMODEL_BULLET_PC REQUIRED IMPORTED_TARGET GLOBAL bullet-float64)
pkg_check_modules(SELFMODEL_URDFDOM_PC REQUIRED IMPORTED_TARGET GLOBAL urdfdom)
# Collision meshes (OBJ, STL, DAE) and the URDF's PyBullet extensions (<contact>), read by the
# library only (private): assimp and TinyXML (already a dependency of urdfdom).
find_package(assimp 5 REQUIRED)
pkg_check_modules(SELFMODEL_TINYXML_PC REQUIRED IMPORTED_TARGET GLOBAL tinyxml)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
# Parallel loops over independent environments/episodes (results never depend on the count).
find_package(OpenMP REQUIRED)

# Stable, exportable interface targets wrapping the pkg-config imports (the package config
# re-creates them on the consumer's side, see cmake/selfmodelConfig.cmake.in).
if(NOT TARGET selfmodel_bullet)
  add_library(selfmodel_bullet INTERFACE)
  target_link_libraries(selfmodel_bullet INTERFACE $<BUILD_INTERFACE:PkgConfig::SELFMODEL_BULLET_PC>)
  add_library(selfmodel_urdfdom INTERFACE)
  target_link_libraries(selfmodel_urdfdom INTERFACE $<BUILD_INTERFACE:PkgConfig::SELFMODEL_URDFDOM_PC>)
endif()

# Check at configure time that btScalar really is double.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "${SELFMODEL_BULLET_PC_CFLAGS}")
string(REPLACE ";" " " CMAKE_REQUIRED_FLAGS "${CMAKE_REQUIRED_FLAGS}")
check_cxx_source_compiles("
#include <LinearMath/btScalar.h>
static_assert(sizeof(btScalar) == 8, \"btScalar must be double\");
int main() { return 0; }" SELFMODEL_BULLET_IS_DOUBLE)
unset(CMAKE_REQUIRED_FLAGS)
if(NOT SELFMODEL_BULLET_IS_DOUBLE)
  message(FATAL_ERROR "Bullet from pkg-config 'bullet-float64' does not have sizeof(btScalar) == 8")
endif()

if(SELFMODEL_BUILD_APPS)
  find_package(CLI11 2.0 REQUIRED)
endif()
if(SELFMODEL_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(SELFMODEL_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
