#pragma once
// LunarLander's Box2D world: the moon, the lander and its two sprung legs, built in Gymnasium's
// creation order. Box2D stays inside lunar_lander_world.cpp; this header names none of its types.

#include <array>
#include <memory>

#include "scenes/lunar_lander/lunar_lander_config.h"

namespace dojo::scenes {

/// Position, velocity and angle of one body, read from Box2D's floats into doubles.
struct LanderBodyState {
  double x = 0.0, y = 0.0;    // m
  double vx = 0.0, vy = 0.0;  // m/s
  double angle = 0.0;         // rad, counter-clockwise
  double angularVelocity = 0.0;
};

/// What an episode's world is built from: the drawn terrain heights and the initial push.
struct LanderWorldSetup {
  double gravity = -10.0;
  /// Smoothed terrain heights at x = 2i m, i = 0 … 10.
  std::array<double, lunar::kChunks> smoothY{};
  /// The push applied to the lander's centre during the first step, N.
  double forceX = 0.0, forceY = 0.0;
};

/// One episode's Box2D world. build() replaces the previous world by a fresh one (Gymnasium v3
/// builds a new world every reset); the world lives inside this object, so building it allocates
/// through Box2D's own allocator only, never operator new.
class LunarLanderWorld {
 public:
  LunarLanderWorld();
  ~LunarLanderWorld();
  LunarLanderWorld(const LunarLanderWorld&) = delete;
  LunarLanderWorld& operator=(const LunarLanderWorld&) = delete;

  /// World, moon (base edge, then ten terrain edges), lander (plus its push), legs −1 then +1 with
  /// their revolute joints, contact listener.
  void build(const LanderWorldSetup& setup);
  /// True once build() has run.
  bool built() const;

  /// Box2D's ApplyForceToCenter on the lander (waking it).
  void applyForceToLander(double fx, double fy);
  /// Box2D's ApplyTorque on the lander (waking it).
  void applyTorqueToLander(double torque);
  /// Box2D's ApplyLinearImpulse on the lander at a world point (waking it).
  void applyImpulseToLander(double ix, double iy, double px, double py);
  /// One world step of 1/50 s with 180 velocity and 60 position iterations.
  void step();

  /// The lander's state.
  LanderBodyState lander() const;
  /// Leg i's state: 0 is the leg on the lander's +x side (Gymnasium's legs[0]), 1 the −x side.
  LanderBodyState leg(int i) const;
  /// False once the lander's island has fallen asleep (the episode ends at rest).
  bool landerAwake() const;
  /// Leg i touches the ground (set by BeginContact, cleared by EndContact).
  bool legContact(int i) const;
  /// The lander's hull touched the ground.
  bool hullContact() const;
  /// The lander's mass, kg.
  double landerMass() const;

  /// Overwrites the lander's and the legs' states (tests: hand-set states), keeping them awake.
  void setBodyStates(const LanderBodyState& lander, const LanderBodyState& leg0, const LanderBodyState& leg1);
  /// Overwrites the contact flags (tests: hand-set states).
  void setContacts(bool hull, bool leg0, bool leg1);

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace dojo::scenes
