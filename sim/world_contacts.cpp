// World's contact queries: what touches the object, with which forces, and every touching pair.
#include <algorithm>
#include <set>

#include "sim/world.hpp"
#include "sim/world_impl.hpp"

namespace graspsim {

using bullet::eig;
using namespace world_detail;

ObjectContacts World::object_contacts() const {
  ObjectContacts out;
  const Impl& s = *impl_;
  std::set<int> links;
  const double dt = model_->physics.time_step_s;
  const int n = s.dispatcher.getNumManifolds();
  for (int i = 0; i < n; ++i) {
    const btPersistentManifold* pm = s.dispatcher.getManifoldByIndexInternal(i);
    const btCollisionObject* a = pm->getBody0();
    const btCollisionObject* b = pm->getBody1();
    const btCollisionObject* other = nullptr;
    if (a == s.object.get()) other = b;
    else if (b == s.object.get()) other = a;
    if (!other) continue;
    for (int k = 0; k < pm->getNumContacts(); ++k) {
      const btManifoldPoint& pt = pm->getContactPoint(k);
      if (pt.getDistance() > kTouchDistance) continue;
      out.max_penetration_m = std::max(out.max_penetration_m, -static_cast<double>(pt.getDistance()));
      if (other->getUserIndex() == kTableTag) {
        out.table_touching = true;
        continue;
      }
      const int link = other->getUserIndex();
      if (link < 0 || link >= static_cast<int>(model_->body_of_link.size())) continue;
      const int body = model_->body_of_link[link];
      if (body < 0 || !model_->bodies[body].hand) continue;
      ++out.hand_points;
      links.insert(link);
      const btVector3 f = (pt.m_normalWorldOnB * pt.m_appliedImpulse + pt.m_lateralFrictionDir1 * pt.m_appliedImpulseLateral1 +
                           pt.m_lateralFrictionDir2 * pt.m_appliedImpulseLateral2) / dt;
      out.hand_force_n += f.length();
    }
  }
  out.hand_links_touching = static_cast<int>(links.size());
  return out;
}

std::vector<int> World::object_contact_bodies() const {
  const Impl& s = *impl_;
  std::vector<int> out;
  for (int i = 0; i < s.dispatcher.getNumManifolds(); ++i) {
    const btPersistentManifold* pm = s.dispatcher.getManifoldByIndexInternal(i);
    const btCollisionObject* other = pm->getBody0() == s.object.get()   ? pm->getBody1()
                                     : pm->getBody1() == s.object.get() ? pm->getBody0()
                                                                        : nullptr;
    if (!other) continue;
    const int link = other->getUserIndex();
    if (link < 0 || link >= static_cast<int>(model_->body_of_link.size())) continue;
    bool touching = false;
    for (int k = 0; k < pm->getNumContacts(); ++k) touching = touching || pm->getContactPoint(k).getDistance() <= kTouchDistance;
    if (touching) out.push_back(model_->body_of_link[link]);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<World::ContactPoint> World::object_contact_points() const {
  const Impl& s = *impl_;
  std::vector<ContactPoint> out;
  for (int i = 0; i < s.dispatcher.getNumManifolds(); ++i) {
    const btPersistentManifold* pm = s.dispatcher.getManifoldByIndexInternal(i);
    const bool object_is_a = pm->getBody0() == s.object.get();
    if (!object_is_a && pm->getBody1() != s.object.get()) continue;
    const btCollisionObject* other = object_is_a ? pm->getBody1() : pm->getBody0();
    const int link = other->getUserIndex();
    if (link < 0 || link >= static_cast<int>(model_->body_of_link.size())) continue;
    const int body = model_->body_of_link[link];
    if (body < 0 || !model_->bodies[body].hand) continue;
    for (int k = 0; k < pm->getNumContacts(); ++k) {
      const btManifoldPoint& pt = pm->getContactPoint(k);
      if (pt.getDistance() > kTouchDistance) continue;
      ContactPoint c;
      c.body = body;
      // Bullet's normal is on body B and points toward A.
      c.point_W = eig(object_is_a ? pt.getPositionWorldOnB() : pt.getPositionWorldOnA());
      c.normal_W = object_is_a ? eig(pt.m_normalWorldOnB) : Eigen::Vector3d(-eig(pt.m_normalWorldOnB));
      c.distance_m = pt.getDistance();
      c.normal_force_n = pt.m_appliedImpulse / model_->physics.time_step_s;
      // Bullet's friction impulses act on body A along the lateral directions: flip them for the object as B.
      const btVector3 friction = (pt.m_lateralFrictionDir1 * pt.m_appliedImpulseLateral1 +
                                  pt.m_lateralFrictionDir2 * pt.m_appliedImpulseLateral2) /
                                 model_->physics.time_step_s;
      c.friction_force_W = object_is_a ? eig(friction) : Eigen::Vector3d(-eig(friction));
      out.push_back(c);
    }
  }
  return out;
}

std::vector<World::ContactPair> World::contact_pairs() const {
  const Impl& s = *impl_;
  auto name = [&](const btCollisionObject* o) -> std::string {
    const int tag = o->getUserIndex();
    if (tag == kObjectTag) return "object";
    if (tag == kTableTag) return "table";
    if (tag >= 0 && tag < static_cast<int>(model_->robot->links.size())) return model_->robot->links[tag].name;
    return "?";
  };
  std::vector<ContactPair> out;
  for (int i = 0; i < s.dispatcher.getNumManifolds(); ++i) {
    const btPersistentManifold* pm = s.dispatcher.getManifoldByIndexInternal(i);
    ContactPair p{name(pm->getBody0()), name(pm->getBody1()), -1e9, 0};
    for (int k = 0; k < pm->getNumContacts(); ++k) {
      const double d = pm->getContactPoint(k).getDistance();
      if (d > kTouchDistance) continue;
      ++p.points;
      p.penetration_m = std::max(p.penetration_m, -d);
    }
    if (p.points > 0) out.push_back(p);
  }
  std::sort(out.begin(), out.end(), [](const ContactPair& x, const ContactPair& y) {
    return x.penetration_m != y.penetration_m ? x.penetration_m > y.penetration_m : x.a + x.b < y.a + y.b;
  });
  return out;
}

}  // namespace graspsim
