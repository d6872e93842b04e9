// Collision: the self-collision table on the original links (World::Impl::build_collision_filter)
// and one collider per link with shapes, with its filter group and mask
// (World::Impl::build_colliders). See world_impl.hpp for the stages.
#include <memory>
#include <vector>

#include "sim/shapes.hpp"
#include "sim/world_impl.hpp"

namespace selfmodel {

using namespace world_detail;  // the Bullet subclasses of world_impl.hpp

void World::Impl::build_collision_filter() {
  const auto& links = model->links;
  const int n = static_cast<int>(links.size()) - 1;
  // Self-collision table on the original links: btMultiBodyLinkCollider's rule as it acted on
  // the unmerged tree (no pairs without self-collision; with exclude_all_parents, PyBullet's
  // URDF_USE_SELF_COLLISION_EXCLUDE_ALL_PARENTS, no ancestor pairs). LinkCollider looks it up.
  allowed_pairs.assign(static_cast<std::size_t>((n + 1) * (n + 1)), 0);
  if (model->self_collision) {
    auto is_ancestor = [&](int a, int b) {  // a is a strict ancestor of b
      for (int l = links[b].parent; l >= 0; l = links[l].parent)
        if (l == a) return true;
      return false;
    };
    // Every link is set up with disableParentCollision (BT_MULTIBODYLINKFLAGS_DISABLE_PARENT_COLLISION),
    // so without exclude_all_parents a link still never collides with its direct parent.
    auto excluded = [&](int a, int b) {
      return model->exclude_all_parents ? is_ancestor(a, b) || is_ancestor(b, a)
                                        : (b > 0 && links[b].parent == a) || (a > 0 && links[a].parent == b);
    };
    for (int a = 0; a <= n; ++a)
      for (int b = 0; b <= n; ++b) allowed_pairs[static_cast<std::size_t>(a * (n + 1) + b)] = a != b && !excluded(a, b);
  }
}

void World::Impl::build_colliders(const std::vector<int>& body_root) {
  const auto& desc = model->link_desc;
  const int n = static_cast<int>(model->links.size()) - 1;
  // Colliders, in link order (PyBullet creates them during the same depth-first pass), one per
  // original link with shapes, attached to its Bullet body. Links without shapes (the massless
  // joint links of the MJCF port) get none: PyBullet gives them an empty collider, but in the
  // Dbvt broadphase (margin 0) an empty compound's inverted AABB is re-inserted into the tree
  // every substep, a fifth of the collision cost for Ant and Humanoid. Their joint limits find
  // their island through LimitConstraint::island_of. A robot without any shape keeps one
  // empty collider per Bullet link, the base excepted as before (else no island would exist).
  bool any_shape = false;
  for (int l = 0; l <= n; ++l) any_shape = any_shape || !desc[l].shapes.empty();
  for (int l = 0; l <= n; ++l) {
    const int body = body_of[l];
    if (any_shape ? desc[l].shapes.empty() : (l == 0 || body_root[static_cast<std::size_t>(body)] != l)) continue;
    auto compound = build_link_compound(desc[l], shapes);  // at the link's own COM frame
    auto col = std::make_unique<LinkCollider>(mb.get(), body - 1, l, &allowed_pairs, n + 1);
    // PyBullet's URDF2Bullet uses a compound's only child at the identity directly. Done here for
    // a single mesh only (the shipped robots keep their one-child compounds, as measured).
    const bool single_mesh = desc[l].shapes.size() == 1 && desc[l].shapes[0].kind == ShapeDesc::Kind::kMesh &&
                             compound->getChildTransform(0) == btTransform::getIdentity();
    col->setCollisionShape(single_mesh ? compound->getChildShape(0) : compound.get());
    col->setFriction(desc[l].friction);
    const ContactInfo& contact = desc[l].contact;  // the URDF's <contact>, as PyBullet's URDF2Bullet
    col->setRestitution(contact.restitution.value_or(0));
    col->setRollingFriction(contact.rolling_friction.value_or(0));
    col->setSpinningFriction(contact.spinning_friction.value_or(0));
    if (contact.stiffness && contact.damping) col->setContactStiffnessAndDamping(*contact.stiffness, *contact.damping);
    if (contact.friction_anchor) col->setCollisionFlags(col->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
    const bool is_static = l == 0 && model->fixed_base;
    const bool shapeless = desc[l].shapes.empty();  // only in a robot without any shape
    const int group = shapeless  ? 0
                      : is_static ? int(btBroadphaseProxy::StaticFilter)
                                  : int(btBroadphaseProxy::DefaultFilter);
    const int mask = shapeless  ? 0
                     : is_static ? int(btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter)
                                 : int(btBroadphaseProxy::AllFilter);
    const bool taken = (body == 0 ? mb->getBaseCollider() : mb->getLink(body - 1).m_collider) != nullptr;
    if (taken || !(com_is_body[l] || shapeless))
      world->extras.push_back({col.get(), body, body_to_com[l]});
    else if (body == 0)
      mb->setBaseCollider(col.get());
    else
      mb->getLink(body - 1).m_collider = col.get();
    world->addCollisionObject(col.get(), group, mask);
    world->robot_colliders.push_back(col.get());
    compounds.push_back(std::move(compound));
    colliders.push_back(std::move(col));
  }
}

}  // namespace selfmodel
