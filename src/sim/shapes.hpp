#pragma once
// Private: Bullet collision shapes of a link, built as PyBullet's URDF importer builds them.
#include <array>
#include <memory>
#include <vector>

#include "sim/bullet.hpp"
#include "sim/robot_model_impl.hpp"

namespace selfmodel {

inline btVector3 bv(const std::array<double, 3>& a) { return btVector3(a[0], a[1], a[2]); }
inline btQuaternion bq(const std::array<double, 4>& q) { return btQuaternion(q[0], q[1], q[2], q[3]); }

/// Builds the compound of one link's collision shapes, posed in the link's inertial frame
/// (PyBullet's convertLinkCollisionShapes; margin 0 as before, see build_link_compound's use for
/// inertia). Every shape created, nested compounds and hulls included, is appended to `owned`.
std::unique_ptr<btCompoundShape> build_link_compound(const LinkDesc& desc,
                                                     std::vector<std::unique_ptr<btCollisionShape>>& owned);

/// PyBullet's inertia for a link without URDF_USE_INERTIA_FROM_FILE: the box inertia of the
/// collision compound's AABB in the inertial frame (compound margin 0.001), for `mass`.
std::array<double, 3> collision_inertia(const LinkDesc& desc, double mass);

}  // namespace selfmodel
