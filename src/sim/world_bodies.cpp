// Bodies: the original links merged across fixed joints into Bullet bodies, each body's mass,
// COM frame and principal inertia, the btMultiBody made of them (World::Impl::build_bodies),
// and the damping correction of bodies with several massive links (World::Impl::correct_damping).
// See world_impl.hpp for the stages.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/shapes.hpp"
#include "sim/world_impl.hpp"

namespace selfmodel {

namespace {

btTransform inertial_frame(const RobotModel::Impl& model, int l) {
  return btTransform(bq(model.link_desc[l].inertial_quat), bv(model.link_desc[l].inertial_xyz));
}
btTransform joint_origin(const RobotModel::Impl& model, int l) {
  return btTransform(bq(model.link_desc[l].joint_quat), bv(model.link_desc[l].joint_xyz));
}

// One Bullet body: the original link whose joint is its joint, and its original links.
struct Body {
  int root = 0;                       // original link whose joint is this body's joint
  std::vector<int> members, massive;  // original links (link order)
};

// Bodies. Each original link either starts a Bullet body of its own or, across a fixed
// joint, joins its parent's body: a fixed joint is a rigid attachment, so the merged body
// moves as the links did (Featherstone's Coriolis and gyroscopic terms, gravity and contact
// Jacobians of a rigid group are those of one body with the summed spatial inertia). Three
// things are per link in Bullet and are kept so:
//  - contacts: one collider per original link with shapes (a manifold is per collider pair
//    and holds at most 4 points), at that link's own COM frame with its own compound (the
//    contact breaking threshold depends on the shape's extent about the collider origin);
//    the one whose frame is the body's COM frame is the body's link.m_collider, the others
//    are ExtraColliders that RobotWorld moves (all in the robot's one island);
//  - self-collision: decided on the original tree (allowed_pairs); a link does not join a
//    body that holds a link it may collide with (then it stays a Bullet link of its own);
//  - damping: btMultiBody damps every link at its own COM (force m v (k + k|v|), torque
//    I w (k + k|w|)), which does not add up over links; for a body with more than one
//    massive link, correct_damping() applies the difference before every substep.
// With one massive link (the MJCF ports' massless joint links above a massive link) the
// body's COM frame is that link's inertial frame and nothing is summed. The children of a
// fixed base are not merged into it.
// Fills body_of (original link -> body) and root_to_link (body root link frame -> link frame).
std::vector<Body> group_links(const RobotModel::Impl& model, bool merge_fixed_links,
                              const std::vector<char>& allowed_pairs, std::vector<int>& body_of,
                              std::vector<btTransform>& root_to_link) {
  const auto& links = model.links;
  const int n = static_cast<int>(links.size()) - 1;
  auto allowed = [&](int a, int b) { return allowed_pairs[static_cast<std::size_t>(a * (n + 1) + b)] != 0; };
  std::vector<Body> bodies;
  body_of.assign(n + 1, 0);
  root_to_link.assign(n + 1, btTransform::getIdentity());
  bodies.push_back({0, {0}, {}});
  for (int l = 1; l <= n; ++l) {
    const int p = links[l].parent;
    const int pb = body_of[p];
    bool merge = merge_fixed_links && model.joints[l - 1].type == JointType::kFixed && !(pb == 0 && model.fixed_base);
    if (merge && !model.link_desc[l].shapes.empty())
      for (int m : bodies[static_cast<std::size_t>(pb)].members)
        if (!model.link_desc[m].shapes.empty() && allowed(m, l)) merge = false;
    if (merge) {
      body_of[l] = pb;
      root_to_link[l] = root_to_link[p] * joint_origin(model, l);
    } else {
      body_of[l] = static_cast<int>(bodies.size());
      bodies.push_back({l, {}, {}});
    }
    bodies[static_cast<std::size_t>(body_of[l])].members.push_back(l);
  }
  for (int l = 0; l <= n; ++l)
    if (links[l].mass > 0) bodies[static_cast<std::size_t>(body_of[l])].massive.push_back(l);  // massless => zero inertia
  return bodies;
}

// Mass, principal inertia and COM frame (in the root link's frame) of a body of several
// massive links: combined COM; inertia about it by the parallel-axis theorem in the first
// massive link's inertial axes, diagonalised (axes kept when it is diagonal to rounding, as
// for the symmetric Ant torso with its four legs).
struct Inertial {
  double mass = 0;
  btVector3 inertia{0, 0, 0};
  btTransform root_to_com;
};
Inertial combine_massive_links(const RobotModel::Impl& model, const Body& b,
                               const std::vector<btTransform>& root_to_link) {
  const auto& links = model.links;
  double mass = 0;
  btVector3 com(0, 0, 0);
  for (int l : b.massive) {
    mass += links[l].mass;
    com += links[l].mass * (root_to_link[l] * inertial_frame(model, l)).getOrigin();
  }
  com /= mass;
  const btMatrix3x3 axes0 = (root_to_link[b.massive[0]] * inertial_frame(model, b.massive[0])).getBasis();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (int l : b.massive) {
    const btTransform frame = root_to_link[l] * inertial_frame(model, l);
    const btMatrix3x3 rot = axes0.transpose() * frame.getBasis();  // link inertial axes -> axes0
    const btVector3 d = axes0.transpose() * (frame.getOrigin() - com);
    const btVector3 in = bv(links[l].inertia_diagonal);
    Eigen::Matrix3d r, dd;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        r(i, j) = rot[i][j];
        dd(i, j) = d[i] * d[j];
      }
    inertia += r * Eigen::Vector3d(in.x(), in.y(), in.z()).asDiagonal() * r.transpose();
    inertia += links[l].mass * (d.length2() * Eigen::Matrix3d::Identity() - dd);
  }
  Inertial out;
  btMatrix3x3 axes = axes0;
  const double scale = inertia.diagonal().cwiseAbs().maxCoeff();
  const double off = std::max({std::abs(inertia(0, 1)), std::abs(inertia(0, 2)), std::abs(inertia(1, 2))});
  if (off <= 1e-12 * scale) {
    out.inertia = btVector3(inertia(0, 0), inertia(1, 1), inertia(2, 2));
  } else {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
    Eigen::Matrix3d v = eig.eigenvectors();
    if (v.determinant() < 0) v.col(2) = -v.col(2);
    const btMatrix3x3 vb(v(0, 0), v(0, 1), v(0, 2), v(1, 0), v(1, 1), v(1, 2), v(2, 0), v(2, 1), v(2, 2));
    axes = axes0 * vb;
    out.inertia = btVector3(eig.eigenvalues()(0), eig.eigenvalues()(1), eig.eigenvalues()(2));
  }
  out.mass = mass;
  btQuaternion q;
  axes.getRotation(q);
  out.root_to_com = btTransform(q, com);
  return out;
}

// Bullet link k − 1 of `mb`: body k's joint (from its root link `l`) to its parent body, then
// no joint damping or friction, the URDF limits and the parent-collision flag.
void setup_link(btMultiBody& mb, const RobotModel::Impl& model, int k, int l, int parent_body,
                const btTransform& offset_a, const btTransform& offset_b, double mass, const btVector3& inertia) {
  const auto& j = model.joints[l - 1];
  const btQuaternion parent_rot_to_this = offset_b.getRotation() * offset_a.inverse().getRotation();
  const btVector3 axis = quatRotate(offset_b.getRotation(), bv(j.axis));  // not normalised
  switch (j.type) {
    case JointType::kFixed:
      mb.setupFixed(k - 1, mass, inertia, parent_body - 1, parent_rot_to_this, offset_a.getOrigin(),
                    -offset_b.getOrigin(), true);
      break;
    case JointType::kRevolute:
    case JointType::kContinuous:
      mb.setupRevolute(k - 1, mass, inertia, parent_body - 1, parent_rot_to_this, axis, offset_a.getOrigin(),
                       -offset_b.getOrigin(), true);
      break;
    case JointType::kPrismatic:
      mb.setupPrismatic(k - 1, mass, inertia, parent_body - 1, parent_rot_to_this, axis, offset_a.getOrigin(),
                        -offset_b.getOrigin(), true);
      break;
  }
  auto& link = mb.getLink(k - 1);
  link.m_jointDamping = 0;
  link.m_jointFriction = 0;
  if (j.limited) {
    link.m_jointLowerLimit = j.lower;
    link.m_jointUpperLimit = j.upper;
  }
  if (model.exclude_all_parents) link.m_flags |= BT_MULTIBODYLINKFLAGS_DISABLE_ALL_PARENT_COLLISION;
}

}  // namespace

std::vector<int> World::Impl::build_bodies() {
  const auto& links = model->links;
  const int n = static_cast<int>(links.size()) - 1;
  std::vector<btTransform> root_to_link;  // body root link frame -> link frame
  const std::vector<Body> bodies = group_links(*model, options.merge_fixed_links, allowed_pairs, body_of, root_to_link);
  const int nb = static_cast<int>(bodies.size()) - 1;  // Bullet links

  // Each body's COM frame (in its root link's frame), mass and principal inertia.
  // link_to_body[l]: original link frame -> its body's COM frame.
  std::vector<btTransform> link_to_body(n + 1);
  std::vector<double> body_mass(nb + 1, 0.0);
  std::vector<btVector3> body_inertia(nb + 1, btVector3(0, 0, 0));
  body_to_com.assign(n + 1, btTransform::getIdentity());
  com_is_body.assign(n + 1, 1);
  for (int k = 0; k <= nb; ++k) {
    const Body& b = bodies[static_cast<std::size_t>(k)];
    if (b.massive.size() <= 1) {
      // The one massive link (else the root) gives the frame, mass and inertia, exactly as
      // without merging; for it link_to_body is computed exactly as without merging too.
      const int f = b.massive.empty() ? b.root : b.massive[0];
      const btTransform root_to_com = root_to_link[f] * inertial_frame(*model, f);
      for (int l : b.members) {
        if (l == f) {
          link_to_body[l] = inertial_frame(*model, l).inverse();
        } else {
          link_to_body[l] = root_to_com.inverse() * root_to_link[l];
          body_to_com[l] = link_to_body[l] * inertial_frame(*model, l);
          com_is_body[l] = 0;
        }
      }
      body_mass[k] = links[f].mass;
      body_inertia[k] = bv(links[f].inertia_diagonal);
      continue;
    }
    const Inertial in = combine_massive_links(*model, b, root_to_link);
    body_mass[k] = in.mass;
    body_inertia[k] = in.inertia;
    for (int l : b.members) {
      link_to_body[l] = in.root_to_com.inverse() * root_to_link[l];
      body_to_com[l] = link_to_body[l] * inertial_frame(*model, l);
      com_is_body[l] = 0;
    }
    DampedBody db;
    db.body = k;
    db.mass = in.mass;
    db.inertia = body_inertia[k];
    for (int l : b.massive)
      db.members.push_back({links[l].mass, bv(links[l].inertia_diagonal), body_to_com[l].getBasis(), body_to_com[l].getOrigin()});
    damped.push_back(db);
  }
  // The Bullet base's COM pose for the robot's nominal base pose (that of link 0's COM frame).
  base_start = btTransform(bq(model->base_orientation), bv(model->base_position));
  if (!com_is_body[0]) base_start = base_start * body_to_com[0].inverse();

  mb = std::make_unique<btMultiBody>(nb, body_mass[0], body_inertia[0], model->fixed_base, false);
  mb->setHasSelfCollision(model->self_collision);
  for (int k = 1; k <= nb; ++k) {
    const int l = bodies[static_cast<std::size_t>(k)].root;
    const int parent = links[l].parent;
    setup_link(*mb, *model, k, l, body_of[parent], link_to_body[parent] * joint_origin(*model, l), link_to_body[l],
               body_mass[k], body_inertia[k]);
  }
  mb->finalizeMultiDof();
  mb->setBaseWorldTransform(base_start);
  world->addMultiBody(mb.get());
  std::vector<int> body_root;
  for (const Body& b : bodies) body_root.push_back(b.root);
  return body_root;
}

// btMultiBody damps each link at its own COM: bias force m v (k + k|v|) and torque
// I w (k + k|w|) in the link frame (computeAccelerationsArticulatedBodyAlgorithmMultiDof, at
// the velocities of the start of the substep). For a body made of several massive links it
// damps the body instead; the difference (body's damping minus the links' damping moved to the
// body's COM) is applied here as an external force and torque on the body, so that the ABA
// sees the links' damping. Called at the start of every substep (RobotWorld).
namespace {

// btMultiBody::localDirToWorld of two vectors in one walk up the tree: each gets the same
// rotations in the same order as from two calls, so the same bits.
void dirs_to_world(const btMultiBody& mb, int link, btVector3& a, btVector3& b) {
  for (int i = link; i != -1; i = mb.getParent(i)) {
    const btQuaternion r = mb.getParentToLocalRot(i).inverse();
    a = quatRotate(r, a);
    b = quatRotate(r, b);
  }
  const btQuaternion r = mb.getWorldToBaseRot().inverse();
  a = quatRotate(r, a);
  b = quatRotate(r, b);
}

}  // namespace

void World::Impl::correct_damping() {
  const double kl = mb->getLinearDamping(), ka = mb->getAngularDamping();
  bool tree = false;
  for (auto& d : damped) {
    btVector3 w, v;  // body frame
    if (d.body == 0) {
      w = quatRotate(mb->getWorldToBaseRot(), mb->getBaseOmega());
      v = quatRotate(mb->getWorldToBaseRot(), mb->getBaseVel());
    } else {
      if (!tree) mb->compTreeLinkVelocities(omega_local.data(), vel_local.data());
      tree = true;
      w = omega_local[static_cast<std::size_t>(d.body)];
      v = vel_local[static_cast<std::size_t>(d.body)];
    }
    btVector3 f = d.mass * v * (kl + kl * v.safeNorm());
    btVector3 t = d.inertia * w * (ka + ka * w.safeNorm());
    for (const auto& m : d.members) {
      const btVector3 wm = m.rot.transpose() * w;
      const btVector3 vm = m.rot.transpose() * (v + w.cross(m.offset));
      const btVector3 fm = m.rot * (m.mass * vm * (kl + kl * vm.safeNorm()));
      f -= fm;
      t -= m.rot * (m.inertia * wm * (ka + ka * wm.safeNorm())) + m.offset.cross(fm);
    }
    btVector3 fw = f, tw = t;
    dirs_to_world(*mb, d.body - 1, fw, tw);
    if (d.body == 0) {
      mb->addBaseForce(fw - d.force);
      mb->addBaseTorque(tw - d.torque);
    } else {
      mb->addLinkForce(d.body - 1, fw - d.force);
      mb->addLinkTorque(d.body - 1, tw - d.torque);
    }
    d.force = fw;
    d.torque = tw;
  }
}

}  // namespace selfmodel
