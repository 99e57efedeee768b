#pragma once
// The complete state of a Box2D 2.4.1 world between two steps, captured from one world and written into
// another built the same way (the same bodies, fixtures and joints created in the same order), so that
// both then step to the same bits. A keyframe of the Box2D plant (sim/box2d_plant.h) is one of these.
//
// What a b2World::Step reads besides the bodies' poses and velocities, and so what is kept (Box2D 2.4.1's
// b2_world.cpp, b2_contact_manager.cpp, b2_broad_phase.h, b2_island.cpp, b2_revolute_joint.cpp):
//  - each body's transform and sweep (b2Sweep: c0, c, a0, a, localCenter, alpha0), velocities, pending
//    force and torque, flags and sleep time;
//  - each revolute joint's accumulated impulses (m_impulse, m_motorImpulse, m_lowerImpulse,
//    m_upperImpulse), which warm-start the next step's solver, with its motor and limit settings;
//  - m_inv_dt0, the inverse of the last step (the warm start is scaled by dtRatio = dt · m_inv_dt0: a new
//    world has 0 there and starts cold), m_newContacts and m_stepComplete;
//  - the contacts, in the order they were created: the world's contact list and every body's contact
//    edges are in reverse creation order, and the island solver visits the touching ones in that order
//    (sequential impulses: another order gives other rounding). Each keeps its manifold (the points'
//    ids and accumulated normal and tangent impulses: the warm start) and flags;
//  - the broad-phase: the dynamic tree node for node (the fat AABBs decide when a proxy is re-inserted
//    and when two proxies get a contact, and the tree's shape the order in which new pairs are found),
//    the proxies' ids and the move buffer.
// The members Box2D keeps private are read and written through pointers to members named in explicit
// template instantiations (where C++ does not apply access checks, [temp.spec]), in box2d_world_state.cpp
// only. Pinned to Box2D 2.4.1: CMake requires that version, and tests/test_box2d_snapshot.cpp steps a
// world and its restored copy side by side and compares every bit.
#include <box2d/box2d.h>

#include <cstdint>
#include <vector>

namespace snakesim {

struct Box2dBodyState {
  b2Transform xf;
  b2Sweep sweep;
  b2Vec2 v;
  float w = 0.f;
  b2Vec2 force;
  float torque = 0.f;
  float sleep_time = 0.f;
  std::uint16_t flags = 0;
  bool has_fixture = false;
};

struct Box2dJointState {
  b2Vec2 impulse;
  float motor_impulse = 0.f, lower_impulse = 0.f, upper_impulse = 0.f;
  float motor_speed = 0.f, max_motor_torque = 0.f;
};

struct Box2dContactState {
  int body_a = 0, body_b = 0;  // indices into the bodies given to CaptureWorld (each has one fixture)
  b2Manifold manifold;
  std::uint32_t flags = 0;
};

struct Box2dWorldState {
  std::vector<Box2dBodyState> bodies;
  std::vector<Box2dJointState> joints;
  std::vector<Box2dContactState> contacts;  // oldest first
  // The broad-phase tree; a leaf's userData holds 1 + the index of its body (0 for free nodes).
  std::vector<b2TreeNode> nodes;
  int root = b2_nullNode, node_count = 0, free_list = b2_nullNode, insertion_count = 0;
  std::vector<int> proxy_ids;    // per body (b2_nullNode without a fixture)
  std::vector<int> move_buffer;  // proxy ids
  int proxy_count = 0;
  float inv_dt0 = 0.f;
  bool new_contacts = false, step_complete = true;
};

// bodies: every body of the world, each with at most one fixture (of one child), in an order the caller
// can give again; joints: every revolute joint. Between steps only (not inside a callback).
Box2dWorldState CaptureWorld(const b2World& world, const std::vector<b2Body*>& bodies,
                             const std::vector<b2RevoluteJoint*>& joints);
// Writes s into world, whose bodies (in the same order as at capture, with a fixture where s has one) and
// joints were created in the same order as those of the captured world. The world's contacts are replaced.
void RestoreWorld(b2World& world, const std::vector<b2Body*>& bodies, const std::vector<b2RevoluteJoint*>& joints,
                  const Box2dWorldState& s);

}  // namespace snakesim
