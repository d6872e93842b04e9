// HullPlaneAlgorithm (src/sim/world_hull_plane.cpp) must give exactly Bullet's contacts: the same
// manifold, point by point and bit by bit, as btConvexPlaneCollisionAlgorithm, over random hull
// motions that cross the contact breaking threshold from above and below, on tilted and moved
// planes, in both argument orders. A bound that forgot the margin, the plane's frame or the
// threshold would keep a contact out that Bullet adds, and fail here.
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <vector>

#include <cmath>
#include <filesystem>
#include <limits>
#include <fstream>
#include <sstream>
#include <string>

#include "selfmodel/experiment/replay.hpp"
#include "selfmodel/sim/world.hpp"
#include "sim/world_impl.hpp"

using namespace selfmodel;
using namespace selfmodel::world_detail;
namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A convex hull as mesh_hull builds them: of random points around the origin, or (`box`) of
// the 8 corners of a box, whose bounding box is the hull itself, so that the early exit's bound
// is tight and a bound short by even the margin shows.
std::unique_ptr<btConvexHullShape> random_hull(std::mt19937_64& rng, bool box) {
  std::uniform_real_distribution<double> u(-1, 1);
  auto hull = std::make_unique<btConvexHullShape>();
  hull->setMargin(0.001);
  const btVector3 scale(0.02 + 0.05 * (u(rng) + 1), 0.02 + 0.05 * (u(rng) + 1), 0.02 + 0.05 * (u(rng) + 1));
  if (box) {
    for (int i = 0; i < 8; ++i) hull->addPoint(btVector3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1) * scale, false);
  }
  for (int i = 0; !box && i < 40; ++i) hull->addPoint(btVector3(u(rng), u(rng), u(rng)) * scale, false);
  hull->recalcLocalAabb();
  hull->optimizeConvexHull();
  hull->recalcLocalAabb();
  return hull;
}

// The other convex shapes HullPlaneAlgorithm serves (kConvexPlaneShapes), of random size, with
// Bullet's default margins (a sphere's and a capsule's margin is their radius).
std::unique_ptr<btConvexShape> random_primitive(std::mt19937_64& rng, int type) {
  std::uniform_real_distribution<double> u(0.02, 0.08);
  switch (type) {
    case SPHERE_SHAPE_PROXYTYPE: return std::make_unique<btSphereShape>(u(rng));
    case CAPSULE_SHAPE_PROXYTYPE: return std::make_unique<btCapsuleShapeZ>(u(rng), 3 * u(rng));
    case BOX_SHAPE_PROXYTYPE: return std::make_unique<btBoxShape>(btVector3(u(rng), u(rng), u(rng)));
    case CYLINDER_SHAPE_PROXYTYPE: return std::make_unique<btCylinderShapeZ>(btVector3(u(rng), u(rng), 2 * u(rng)));
    default: {  // MULTI_SPHERE_SHAPE_PROXYTYPE: two spheres, as the MJCF ports' capsules
      const btVector3 pos[2] = {btVector3(u(rng), -u(rng), 2 * u(rng)), btVector3(-u(rng), u(rng), -2 * u(rng))};
      const btScalar radii[2] = {u(rng), u(rng)};
      return std::make_unique<btMultiSphereShape>(pos, radii, 2);
    }
  }
}

btQuaternion random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  btQuaternion q(g(rng), g(rng), g(rng), g(rng));
  return q.normalized();
}

struct Point {
  btVector3 a, b, normal;
  double distance;
  bool operator==(const Point& o) const {
    return a == o.a && b == o.b && normal == o.normal && distance == o.distance;
  }
};

std::vector<Point> points_of(btCollisionAlgorithm& algo) {
  btManifoldArray manifolds;
  algo.getAllContactManifolds(manifolds);
  std::vector<Point> out;
  for (int m = 0; m < manifolds.size(); ++m)
    for (int i = 0; i < manifolds[m]->getNumContacts(); ++i) {
      const btManifoldPoint& p = manifolds[m]->getContactPoint(i);
      out.push_back({p.m_positionWorldOnA, p.m_positionWorldOnB, p.m_normalWorldOnB, p.getDistance()});
    }
  return out;
}

// One hull (or, with `type` not a hull's, a primitive of that type) and one plane moved along a
// random path, processed by Bullet's algorithm and by ours side by side (each with its own
// manifold); returns how many substeps ours skipped.
int compare_along_path(std::uint64_t seed, bool swapped, int* substeps_with_contacts,
                       int type = CONVEX_HULL_SHAPE_PROXYTYPE) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  // Even seeds: box hulls turning only about a horizontal plane's normal (tight bound);
  // odd seeds: random hulls tumbling over tilted, moved planes.
  const bool tight = seed % 2 == 0;
  std::unique_ptr<btConvexShape> hull;
  if (type == CONVEX_HULL_SHAPE_PROXYTYPE)
    hull = random_hull(rng, tight);
  else
    hull = random_primitive(rng, type);
  const btVector3 normal = tight ? btVector3(0, 0, 1) : btVector3(0.2 * u(rng), 0.2 * u(rng), 1).normalized();
  const double constant = tight ? 0.0 : 0.1 * u(rng);
  btStaticPlaneShape plane(normal, constant);
  btCollisionObject hull_obj, plane_obj;
  hull_obj.setCollisionShape(hull.get());
  plane_obj.setCollisionShape(&plane);
  plane_obj.setWorldTransform(tight ? btTransform::getIdentity()
                                            : btTransform(random_rotation(rng) * btQuaternion(0, 0, 0, 1),
                                                          btVector3(0.3 * u(rng), 0.3 * u(rng), 0.05 * u(rng))));
  // Keep the plane near horizontal so the hull crosses it: tilt only a little.
  if (!tight) {
    btQuaternion small(btVector3(u(rng), u(rng), 0).normalized(), 0.2 * u(rng));
    plane_obj.setWorldTransform(btTransform(small, plane_obj.getWorldTransform().getOrigin()));
  }
  const btScalar threshold = gContactBreakingThreshold;
  btVector3 pos(0, 0, 0.3);
  btQuaternion rot = tight ? btQuaternion(btVector3(0, 0, 1), 3 * u(rng)) : random_rotation(rng);
  btCollisionAlgorithmConstructionInfo ci(&dispatcher, 1);
  ci.m_manifold = nullptr;

  auto wrap_pair = [&](btCollisionObjectWrapper& h, btCollisionObjectWrapper& p) {
    return swapped ? std::make_pair(&p, &h) : std::make_pair(&h, &p);
  };
  btCollisionObjectWrapper h0(nullptr, hull.get(), &hull_obj, hull_obj.getWorldTransform(), -1, -1);
  btCollisionObjectWrapper p0(nullptr, &plane, &plane_obj, plane_obj.getWorldTransform(), -1, -1);
  auto [a0, b0] = wrap_pair(h0, p0);
  btConvexPlaneCollisionAlgorithm bullet(nullptr, ci, a0, b0, swapped, 1, 0);
  HullPlaneAlgorithm ours(ci, a0, b0, swapped, 1, 0);
  btDispatcherInfo info;
  int skipped = 0;
  *substeps_with_contacts = 0;
  for (int t = 0; t < 400; ++t) {
    // A path that dips below the plane and climbs far above it, slowly enough (<= 3 mm per
    // substep) to spend several substeps inside the breaking threshold's band on each crossing.
    const double height = 0.5 * threshold + (0.15 + 0.01 * u(rng)) * std::sin(0.02 * t + 0.3 * (seed % 7));
    pos = btVector3(pos.x() + 0.01 * u(rng), pos.y() + 0.01 * u(rng), height);
    const btVector3 axis = tight ? btVector3(0, 0, 1) : btVector3(u(rng), u(rng), u(rng)).normalized();
    rot = (rot * btQuaternion(axis, 0.02 * u(rng))).normalized();
    hull_obj.setWorldTransform(btTransform(rot, plane_obj.getWorldTransform() * pos));
    btCollisionObjectWrapper h(nullptr, hull.get(), &hull_obj, hull_obj.getWorldTransform(), -1, -1);
    btCollisionObjectWrapper p(nullptr, &plane, &plane_obj, plane_obj.getWorldTransform(), -1, -1);
    auto [a, b] = wrap_pair(h, p);
    btManifoldResult r_bullet(a, b), r_ours(a, b);
    bullet.processCollision(a, b, info, &r_bullet);
    const std::vector<Point> before = points_of(ours);
    ours.processCollision(a, b, info, &r_ours);
    const std::vector<Point> expect = points_of(bullet), got = points_of(ours);
    EXPECT_EQ(expect.size(), got.size()) << "seed " << seed << " substep " << t;
    if (expect.size() == got.size()) {
      for (std::size_t i = 0; i < expect.size(); ++i) {
        EXPECT_TRUE(expect[i] == got[i]) << "seed " << seed << " substep " << t << " point " << i;
      }
    }
    if (!expect.empty()) ++*substeps_with_contacts;
    // A substep on which ours added nothing to an empty manifold while Bullet also added
    // nothing is one it may have skipped; count those where the box test was decisive.
    if (before.empty() && got.empty()) ++skipped;
  }
  return skipped;
}

}  // namespace

TEST(HullPlaneAlgorithm, SameContactsAsBulletOnRandomPaths) {
  int with_contacts = 0, empty = 0;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    for (bool swapped : {false, true}) {
      int c = 0;
      empty += compare_along_path(seed, swapped, &c);
      with_contacts += c;
    }
  }
  // The paths must exercise both regimes, or the comparison proves little.
  EXPECT_GT(with_contacts, 2000);
  EXPECT_GT(empty, 2000);
}

TEST(HullPlaneAlgorithm, SameContactsAsBulletForEveryConvexPrimitive) {
  for (const int type : kConvexPlaneShapes) {
    if (type == CONVEX_HULL_SHAPE_PROXYTYPE) continue;  // the test above
    int with_contacts = 0, empty = 0;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      for (bool swapped : {false, true}) {
        int c = 0;
        empty += compare_along_path(seed, swapped, &c, type);
        with_contacts += c;
      }
    }
    EXPECT_GT(with_contacts, 500) << "shape type " << type;
    EXPECT_GT(empty, 500) << "shape type " << type;
  }
}

TEST(HullPlaneAlgorithm, InstalledForEveryConvexPrimitive) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  HullPlaneCreateFunc fwd, rev;
  ASSERT_TRUE(install_hull_plane_algorithm(dispatcher, config, fwd, rev));
  std::mt19937_64 rng(1);
  for (const int type : kConvexPlaneShapes) {
    // The dispatcher's table is protected; a fresh algorithm of each pair shows which it uses.
    std::unique_ptr<btConvexShape> shape;
    if (type == CONVEX_HULL_SHAPE_PROXYTYPE)
      shape = random_hull(rng, false);
    else
      shape = random_primitive(rng, type);
    btConvexShape* s = shape.get();
    btStaticPlaneShape plane(btVector3(0, 0, 1), 0);
    btCollisionObject a, b;
    a.setCollisionShape(s);
    b.setCollisionShape(&plane);
    btCollisionObjectWrapper wa(nullptr, s, &a, a.getWorldTransform(), -1, -1);
    btCollisionObjectWrapper wb(nullptr, &plane, &b, b.getWorldTransform(), -1, -1);
    for (bool swapped : {false, true}) {
      btCollisionAlgorithm* algo = swapped ? dispatcher.findAlgorithm(&wb, &wa, nullptr, BT_CONTACT_POINT_ALGORITHMS)
                                           : dispatcher.findAlgorithm(&wa, &wb, nullptr, BT_CONTACT_POINT_ALGORITHMS);
      EXPECT_NE(dynamic_cast<HullPlaneAlgorithm*>(algo), nullptr) << "shape type " << type << " swapped " << swapped;
      algo->~btCollisionAlgorithm();
      dispatcher.freeCollisionAlgorithm(algo);
    }
  }
}

TEST(HullPlaneAlgorithm, InstalledForTheDefaultConfigurationOnly) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  HullPlaneCreateFunc fwd, rev;
  ASSERT_TRUE(install_hull_plane_algorithm(dispatcher, config, fwd, rev));
  EXPECT_FALSE(fwd.m_swapped);
  EXPECT_TRUE(rev.m_swapped);
  // With perturbation on, the box test does not bound the points: Bullet's algorithm stays.
  btDefaultCollisionConfiguration perturbing;
  perturbing.setPlaneConvexMultipointIterations(3, 3);
  btCollisionDispatcher d2(&perturbing);
  HullPlaneCreateFunc f2, r2;
  EXPECT_FALSE(install_hull_plane_algorithm(d2, perturbing, f2, r2));
}

TEST(HullPlaneAlgorithm, LaikagoTrajectoriesUnchanged) {
  // The mesh robot stepped through World (which installs the algorithm) from the zero start:
  // PyBullet's two reference sequences and 300 steps of random actions (falls, rolls, many
  // hulls in and out of contact). The committed trajectories were written by the build before
  // the algorithm existed (Bullet's own hull-plane code); a change of the last of 9 digits of
  // any value, in any row, fails. tests/data/laikago/trajectories/README.md says how to remake
  // them when a physics change is meant.
  const fs::path data = fs::path(SELFMODEL_TEST_DATA_DIR) / "laikago";
  const fs::path out_dir = fs::temp_directory_path() / "selfmodel_hull_plane_test";
  fs::create_directories(out_dir);
  for (const std::string name : {"Laikago_A", "Laikago_B", "random_300"}) {
    const fs::path out = out_dir / (name + ".csv");
    const ReplayFileSummary s = replay_actions_file((fs::path(SELFMODEL_SOURCE_DIR) / "configs/robots/laikago.yaml").string(),
                                                    data / ("actions_" + name + ".csv"), RunOutput{out, true, {}}, ResetMode::kZero, 0);
    EXPECT_EQ(s.rows, s.steps + 1) << name;
    EXPECT_EQ(read_text(out), read_text(data / "trajectories" / (name + ".csv"))) << name;
  }
  fs::remove_all(out_dir);
}

namespace {

// A link-like compound (with its dynamic tree): box and random hulls at random child poses, a
// sphere, and a nested compound of two hulls, as the URDF loader builds links.
struct LinkShapes {
  std::vector<std::unique_ptr<btCollisionShape>> owned;
  std::unique_ptr<btCompoundShape> compound = std::make_unique<btCompoundShape>();
};

LinkShapes random_link(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  LinkShapes s;
  auto place = [&] { return btTransform(random_rotation(rng), btVector3(0.2 * u(rng), 0.2 * u(rng), 0.1 * u(rng))); };
  for (int i = 0; i < 6; ++i) {
    s.owned.push_back(random_hull(rng, i % 2 == 0));
    s.compound->addChildShape(place(), s.owned.back().get());
  }
  s.owned.push_back(std::make_unique<btSphereShape>(0.03));
  s.compound->addChildShape(place(), s.owned.back().get());
  auto nested = std::make_unique<btCompoundShape>();
  for (int i = 0; i < 2; ++i) {
    s.owned.push_back(random_hull(rng, false));
    nested->addChildShape(place(), s.owned.back().get());
  }
  s.compound->addChildShape(place(), nested.get());
  s.owned.push_back(std::move(nested));
  return s;
}


}  // namespace

namespace {

// Bullet's algorithm and ours for one link shape moving over the ground compound (a plane child
// at the identity, as World builds it), each with its own dispatcher (our algorithms installed
// in ours only): the manifolds in order, every point bit for bit, every substep. Substeps with a
// non-finite pose run the general path, which must drop and re-create child pairs as Bullet
// does. Returns the number of (substep, manifold) with contacts.
template <class Ours>
int compare_ground_pair(btCollisionShape* link_shape, std::uint64_t seed, bool ground_first) {
  std::mt19937_64 rng(seed * 7919);
  std::uniform_real_distribution<double> u(-1, 1);
  btStaticPlaneShape plane(btVector3(0, 0, 1), 0);
  btCompoundShape ground;
  ground.addChildShape(btTransform::getIdentity(), &plane);
  EXPECT_TRUE(GroundCompoundAlgorithm::is_ground(&ground));
  btDefaultCollisionConfiguration config_b, config_o;
  btCollisionDispatcher dispatcher_b(&config_b), dispatcher_o(&config_o);
  HullPlaneCreateFunc hp, ph;
  GroundCompoundCreateFunc gc;
  GroundConvexCreateFunc gh, hg;
  CompoundPlaneCreateFunc cp, pc;
  EXPECT_TRUE(install_hull_plane_algorithm(dispatcher_o, config_o, hp, ph));
  EXPECT_TRUE(install_ground_compound_algorithm(dispatcher_o, config_o, gc, gh, hg));
  EXPECT_TRUE(install_compound_plane_algorithm(dispatcher_o, config_o, cp, pc));
  btCollisionObject link_obj, ground_obj;
  link_obj.setCollisionShape(link_shape);
  ground_obj.setCollisionShape(&ground);
  btQuaternion rot = random_rotation(rng);
  link_obj.setWorldTransform(btTransform(rot, btVector3(0, 0, 0.4)));
  auto wraps = [&](btCollisionObjectWrapper& l, btCollisionObjectWrapper& g) {
    return ground_first ? std::make_pair(&g, &l) : std::make_pair(&l, &g);
  };
  btCollisionObjectWrapper l0(nullptr, link_shape, &link_obj, link_obj.getWorldTransform(), -1, -1);
  btCollisionObjectWrapper g0(nullptr, &ground, &ground_obj, ground_obj.getWorldTransform(), -1, -1);
  auto [a0, b0] = wraps(l0, g0);
  btCollisionAlgorithm* bullet = dispatcher_b.findAlgorithm(a0, b0, nullptr, BT_CONTACT_POINT_ALGORITHMS);
  btCollisionAlgorithm* ours = dispatcher_o.findAlgorithm(a0, b0, nullptr, BT_CONTACT_POINT_ALGORITHMS);
  EXPECT_NE(dynamic_cast<Ours*>(ours), nullptr);
  EXPECT_EQ(dynamic_cast<Ours*>(bullet), nullptr);
  btDispatcherInfo info;
  int with_contacts = 0;
  for (int t = 0; t < 300; ++t) {
    const double height = 0.05 + 0.3 * std::sin(0.02 * t + double(seed));
    rot = (rot * btQuaternion(btVector3(u(rng), u(rng), u(rng)).normalized(), 0.03 * u(rng))).normalized();
    btVector3 origin(0.1 * std::sin(0.01 * t), 0.1 * std::cos(0.013 * t), height);
    if (t % 97 == 50) origin.setZ(std::numeric_limits<double>::quiet_NaN());  // a blown-up substep
    link_obj.setWorldTransform(btTransform(rot, origin));
    btCollisionObjectWrapper l(nullptr, link_shape, &link_obj, link_obj.getWorldTransform(), -1, -1);
    btCollisionObjectWrapper g(nullptr, &ground, &ground_obj, ground_obj.getWorldTransform(), -1, -1);
    auto [a, b] = wraps(l, g);
    btManifoldResult rb(a, b), ro(a, b);
    bullet->processCollision(a, b, info, &rb);
    ours->processCollision(a, b, info, &ro);
    btManifoldArray mb, mo;
    bullet->getAllContactManifolds(mb);
    ours->getAllContactManifolds(mo);
    EXPECT_EQ(mb.size(), mo.size()) << "seed " << seed << " substep " << t;
    if (mb.size() != mo.size()) break;
    for (int m = 0; m < mb.size(); ++m) {
      EXPECT_EQ(mb[m]->getNumContacts(), mo[m]->getNumContacts()) << "seed " << seed << " substep " << t << " manifold " << m;
      if (mb[m]->getNumContacts() != mo[m]->getNumContacts()) break;
      for (int i = 0; i < mb[m]->getNumContacts(); ++i) {
        const btManifoldPoint& p = mb[m]->getContactPoint(i);
        const btManifoldPoint& q = mo[m]->getContactPoint(i);
        if (std::isnan(p.getDistance())) {
          EXPECT_TRUE(std::isnan(q.getDistance()));
          continue;
        }
        EXPECT_TRUE(p.m_positionWorldOnB == q.m_positionWorldOnB && p.m_normalWorldOnB == q.m_normalWorldOnB &&
                    p.getDistance() == q.getDistance() && p.m_index0 == q.m_index0 && p.m_index1 == q.m_index1 &&
                    p.m_partId0 == q.m_partId0 && p.m_partId1 == q.m_partId1)
            << "seed " << seed << " substep " << t << " manifold " << m << " point " << i;
      }
      if (mb[m]->getNumContacts() > 0) ++with_contacts;
    }
  }
  bullet->~btCollisionAlgorithm();
  dispatcher_b.freeCollisionAlgorithm(bullet);
  ours->~btCollisionAlgorithm();
  dispatcher_o.freeCollisionAlgorithm(ours);
  return with_contacts;
}

}  // namespace

TEST(GroundCompoundAlgorithm, SameManifoldsAsBulletsCompoundCompound) {
  int with_contacts = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    std::mt19937_64 rng(seed);
    LinkShapes link = random_link(rng);
    with_contacts += compare_ground_pair<GroundCompoundAlgorithm>(link.compound.get(), seed, seed % 2 == 1);
  }
  EXPECT_GT(with_contacts, 1000);
}

TEST(GroundConvexAlgorithm, SameManifoldsAsBulletsCompoundConvex) {
  int with_contacts = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    std::mt19937_64 rng(seed);
    auto hull = random_hull(rng, seed % 3 == 0);
    with_contacts += compare_ground_pair<GroundConvexAlgorithm>(hull.get(), seed, seed % 2 == 1);
  }
  EXPECT_GT(with_contacts, 500);
}
