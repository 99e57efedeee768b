#include "sim/box2d_world_state.h"

#include <algorithm>
#include <cassert>
#include <cstring>
#include <stdexcept>
#include <unordered_map>

namespace snakesim {
namespace {

// Access to a private member through a pointer to member named in an explicit instantiation, where access
// is not checked: MemberOf(Tag{}) is that pointer.
template <class Tag, typename Tag::type M>
struct Expose {
  friend typename Tag::type MemberOf(Tag) { return M; }
};

#define SNAKESIM_EXPOSE(NAME, CLASS, TYPE, MEMBER) \
  struct NAME {                                    \
    using type = TYPE CLASS::*;                    \
    friend type MemberOf(NAME);                    \
  };                                               \
  template struct Expose<NAME, &CLASS::MEMBER>;

SNAKESIM_EXPOSE(BodyXf, b2Body, b2Transform, m_xf)
SNAKESIM_EXPOSE(BodySweep, b2Body, b2Sweep, m_sweep)
SNAKESIM_EXPOSE(BodyForce, b2Body, b2Vec2, m_force)
SNAKESIM_EXPOSE(BodyTorque, b2Body, float, m_torque)
SNAKESIM_EXPOSE(BodySleep, b2Body, float, m_sleepTime)
SNAKESIM_EXPOSE(BodyFlags, b2Body, uint16, m_flags)
SNAKESIM_EXPOSE(JointImpulse, b2RevoluteJoint, b2Vec2, m_impulse)
SNAKESIM_EXPOSE(JointMotorImpulse, b2RevoluteJoint, float, m_motorImpulse)
SNAKESIM_EXPOSE(JointLowerImpulse, b2RevoluteJoint, float, m_lowerImpulse)
SNAKESIM_EXPOSE(JointUpperImpulse, b2RevoluteJoint, float, m_upperImpulse)
SNAKESIM_EXPOSE(WorldInvDt0, b2World, float, m_inv_dt0)
SNAKESIM_EXPOSE(WorldNewContacts, b2World, bool, m_newContacts)
SNAKESIM_EXPOSE(WorldStepComplete, b2World, bool, m_stepComplete)
SNAKESIM_EXPOSE(BroadTree, b2BroadPhase, b2DynamicTree, m_tree)
SNAKESIM_EXPOSE(BroadProxyCount, b2BroadPhase, int32, m_proxyCount)
SNAKESIM_EXPOSE(BroadMoveBuffer, b2BroadPhase, int32*, m_moveBuffer)
SNAKESIM_EXPOSE(BroadMoveCapacity, b2BroadPhase, int32, m_moveCapacity)
SNAKESIM_EXPOSE(BroadMoveCount, b2BroadPhase, int32, m_moveCount)
SNAKESIM_EXPOSE(TreeRoot, b2DynamicTree, int32, m_root)
SNAKESIM_EXPOSE(TreeNodes, b2DynamicTree, b2TreeNode*, m_nodes)
SNAKESIM_EXPOSE(TreeNodeCount, b2DynamicTree, int32, m_nodeCount)
SNAKESIM_EXPOSE(TreeNodeCapacity, b2DynamicTree, int32, m_nodeCapacity)
SNAKESIM_EXPOSE(TreeFreeList, b2DynamicTree, int32, m_freeList)
SNAKESIM_EXPOSE(TreeInsertionCount, b2DynamicTree, int32, m_insertionCount)
SNAKESIM_EXPOSE(FixtureProxies, b2Fixture, b2FixtureProxy*, m_proxies)
SNAKESIM_EXPOSE(ContactFlags, b2Contact, uint32, m_flags)

#undef SNAKESIM_EXPOSE

template <class Tag, class Object>
auto& Get(Object& o) {
  return o.*MemberOf(Tag{});
}

b2ContactManager& ContactManager(b2World& w) {
  // b2World hands out only a const reference; the world itself is not const.
  return const_cast<b2ContactManager&>(w.GetContactManager());
}

}  // namespace

Box2dWorldState CaptureWorld(const b2World& world_c, const std::vector<b2Body*>& bodies,
                             const std::vector<b2RevoluteJoint*>& joints) {
  b2World& world = const_cast<b2World&>(world_c);  // read only
  Box2dWorldState s;
  std::unordered_map<const b2Body*, int> index;
  for (std::size_t i = 0; i < bodies.size(); ++i) index[bodies[i]] = static_cast<int>(i);
  std::unordered_map<const void*, int> proxy_owner;  // b2FixtureProxy* -> body index
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    b2Body& b = *bodies[i];
    Box2dBodyState bs;
    bs.xf = Get<BodyXf>(b);
    bs.sweep = Get<BodySweep>(b);
    bs.v = b.GetLinearVelocity();
    bs.w = b.GetAngularVelocity();
    bs.force = Get<BodyForce>(b);
    bs.torque = Get<BodyTorque>(b);
    bs.sleep_time = Get<BodySleep>(b);
    bs.flags = Get<BodyFlags>(b);
    int proxy = b2_nullNode;
    if (b2Fixture* f = b.GetFixtureList()) {
      if (f->GetNext() || f->GetShape()->GetChildCount() != 1)
        throw std::logic_error("CaptureWorld: a body with more than one fixture or child");
      bs.has_fixture = true;
      b2FixtureProxy* p = Get<FixtureProxies>(*f);
      proxy = p[0].proxyId;
      proxy_owner[&p[0]] = static_cast<int>(i);
    }
    s.proxy_ids.push_back(proxy);
    s.bodies.push_back(bs);
  }
  for (b2RevoluteJoint* j : joints) {
    Box2dJointState js;
    js.impulse = Get<JointImpulse>(*j);
    js.motor_impulse = Get<JointMotorImpulse>(*j);
    js.lower_impulse = Get<JointLowerImpulse>(*j);
    js.upper_impulse = Get<JointUpperImpulse>(*j);
    js.motor_speed = j->GetMotorSpeed();
    js.max_motor_torque = j->GetMaxMotorTorque();
    s.joints.push_back(js);
  }
  for (b2Contact* c = world.GetContactList(); c; c = c->GetNext()) {
    Box2dContactState cs;
    cs.body_a = index.at(c->GetFixtureA()->GetBody());
    cs.body_b = index.at(c->GetFixtureB()->GetBody());
    cs.manifold = *c->GetManifold();
    cs.flags = Get<ContactFlags>(*c);
    s.contacts.push_back(cs);
  }
  std::reverse(s.contacts.begin(), s.contacts.end());  // the list is newest first
  b2BroadPhase& bp = ContactManager(world).m_broadPhase;
  b2DynamicTree& tree = Get<BroadTree>(bp);
  const b2TreeNode* nodes = Get<TreeNodes>(tree);
  s.nodes.assign(nodes, nodes + Get<TreeNodeCapacity>(tree));
  for (b2TreeNode& n : s.nodes) {
    const bool leaf = n.height == 0;
    n.userData = leaf ? reinterpret_cast<void*>(static_cast<std::uintptr_t>(1 + proxy_owner.at(n.userData)))
                      : nullptr;
  }
  s.root = Get<TreeRoot>(tree);
  s.node_count = Get<TreeNodeCount>(tree);
  s.free_list = Get<TreeFreeList>(tree);
  s.insertion_count = Get<TreeInsertionCount>(tree);
  const int32* moves = Get<BroadMoveBuffer>(bp);
  s.move_buffer.assign(moves, moves + Get<BroadMoveCount>(bp));
  s.proxy_count = Get<BroadProxyCount>(bp);
  s.inv_dt0 = Get<WorldInvDt0>(world);
  s.new_contacts = Get<WorldNewContacts>(world);
  s.step_complete = Get<WorldStepComplete>(world);
  return s;
}

void RestoreWorld(b2World& world, const std::vector<b2Body*>& bodies, const std::vector<b2RevoluteJoint*>& joints,
                  const Box2dWorldState& s) {
  if (bodies.size() != s.bodies.size() || joints.size() != s.joints.size())
    throw std::logic_error("RestoreWorld: another world (bodies or joints differ)");
  b2ContactManager& cm = ContactManager(world);
  // The contacts the new world made so far (none before its first step, normally) go first.
  while (b2Contact* c = world.GetContactList()) cm.Destroy(c);
  std::vector<b2FixtureProxy*> proxies(bodies.size(), nullptr);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    b2Body& b = *bodies[i];
    const Box2dBodyState& bs = s.bodies[i];
    if (static_cast<bool>(b.GetFixtureList()) != bs.has_fixture)
      throw std::logic_error("RestoreWorld: the bodies' fixtures differ");
    Get<BodyXf>(b) = bs.xf;
    Get<BodySweep>(b) = bs.sweep;
    b.SetLinearVelocity(bs.v);
    b.SetAngularVelocity(bs.w);
    Get<BodyForce>(b) = bs.force;
    Get<BodyTorque>(b) = bs.torque;
    if (bs.has_fixture) {
      proxies[i] = &Get<FixtureProxies>(*b.GetFixtureList())[0];
      proxies[i]->proxyId = s.proxy_ids[i];
    }
  }
  for (std::size_t i = 0; i < joints.size(); ++i) {
    b2RevoluteJoint& j = *joints[i];
    const Box2dJointState& js = s.joints[i];
    j.SetMotorSpeed(js.motor_speed);
    j.SetMaxMotorTorque(js.max_motor_torque);
    Get<JointImpulse>(j) = js.impulse;
    Get<JointMotorImpulse>(j) = js.motor_impulse;
    Get<JointLowerImpulse>(j) = js.lower_impulse;
    Get<JointUpperImpulse>(j) = js.upper_impulse;
  }
  // The tree, node for node, with the leaves pointing at this world's proxies.
  b2BroadPhase& bp = cm.m_broadPhase;
  b2DynamicTree& tree = Get<BroadTree>(bp);
  b2TreeNode*& nodes = Get<TreeNodes>(tree);
  b2Free(nodes);
  const int capacity = static_cast<int>(s.nodes.size());
  nodes = static_cast<b2TreeNode*>(b2Alloc(capacity * static_cast<int32>(sizeof(b2TreeNode))));
  std::memcpy(static_cast<void*>(nodes), s.nodes.data(), sizeof(b2TreeNode) * s.nodes.size());
  for (int k = 0; k < capacity; ++k)
    if (nodes[k].height == 0) {
      const std::uintptr_t owner = reinterpret_cast<std::uintptr_t>(nodes[k].userData);
      nodes[k].userData = proxies.at(owner - 1);
    }
  Get<TreeNodeCapacity>(tree) = capacity;
  Get<TreeRoot>(tree) = s.root;
  Get<TreeNodeCount>(tree) = s.node_count;
  Get<TreeFreeList>(tree) = s.free_list;
  Get<TreeInsertionCount>(tree) = s.insertion_count;
  int32*& moves = Get<BroadMoveBuffer>(bp);
  int32& move_capacity = Get<BroadMoveCapacity>(bp);
  if (static_cast<int>(s.move_buffer.size()) > move_capacity) {
    b2Free(moves);
    move_capacity = static_cast<int32>(s.move_buffer.size());
    moves = static_cast<int32*>(b2Alloc(move_capacity * static_cast<int32>(sizeof(int32))));
  }
  std::copy(s.move_buffer.begin(), s.move_buffer.end(), moves);
  Get<BroadMoveCount>(bp) = static_cast<int32>(s.move_buffer.size());
  Get<BroadProxyCount>(bp) = s.proxy_count;
  // The contacts again, oldest first (AddPair puts each at the head of the lists, as when it was made).
  for (const Box2dContactState& cs : s.contacts) {
    b2FixtureProxy* a = proxies.at(static_cast<std::size_t>(cs.body_a));
    b2FixtureProxy* b = proxies.at(static_cast<std::size_t>(cs.body_b));
    const int before = cm.m_contactCount;
    cm.AddPair(a, b);
    b2Contact* c = cm.m_contactList;
    if (cm.m_contactCount != before + 1 || c->GetFixtureA() != a->fixture || c->GetFixtureB() != b->fixture)
      throw std::logic_error("RestoreWorld: a contact could not be made again");
    *c->GetManifold() = cs.manifold;
    Get<ContactFlags>(*c) = cs.flags;
  }
  // Last: waking a body (a velocity, a new contact) clears its sleep time.
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    Get<BodySleep>(*bodies[i]) = s.bodies[i].sleep_time;
    Get<BodyFlags>(*bodies[i]) = s.bodies[i].flags;
  }
  Get<WorldInvDt0>(world) = s.inv_dt0;
  Get<WorldNewContacts>(world) = s.new_contacts;
  Get<WorldStepComplete>(world) = s.step_complete;
}

}  // namespace snakesim
