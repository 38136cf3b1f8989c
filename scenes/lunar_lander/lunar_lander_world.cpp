// LunarLander's world on Box2D 2.4.1, built as gymnasium/envs/box2d/lunar_lander.py builds it with
// pybox2d (Box2D 2.3). Every value crosses into Box2D as a float, where pybox2d converts it.
//
// 1. A fresh b2World((0, g)) per episode; sleep, warm starting and continuous physics on (defaults).
// 2. moon: a static body whose first fixture is the edge (0, 0)–(W, 0) with the default fixture
//    definition (friction 0.2), then ten two-sided terrain edges with density 0, friction 0.1.
// 3. lander at (W/2, H): the hull polygon, density 5, friction 0.1, restitution 0, category 0x10,
//    mask 0x1, and the initial push ApplyForceToCenter(F, wake), which acts in the first step.
// 4. legs for i = −1 then +1 at (W/2 − i·20/30, H), angle 0.05·i: a 2×8 px half-extent box,
//    density 1, friction 0.2 (default), category 0x20, mask 0x1; a revolute joint lander→leg with
//    localAnchorA (0, 0), localAnchorB (i·20/30, 18/30), a motor of 40 N·m at 0.3·i rad/s, limits
//    [0.4, 0.9] (i = −1) or [−0.9, −0.4] (i = +1), and referenceAngle = leg angle − lander angle,
//    which pybox2d's revoluteJointDef sets implicitly (C++ Box2D defaults it to 0).
// 5. The contact listener: a contact with the hull sets game over; a leg's contact flag follows its
//    BeginContact / EndContact.
#include "scenes/lunar_lander/lunar_lander_world.h"

#include <optional>

#include <box2d/box2d.h>

namespace dojo::scenes {

// Tracks the hull's and the legs' contacts, as Gymnasium's ContactDetector does.
class LanderContactListener final : public b2ContactListener {
 public:
  b2Body* lander = nullptr;
  std::array<b2Body*, 2> legs{};
  bool hull = false;
  std::array<bool, 2> legContact{};

  void BeginContact(b2Contact* contact) override {
    const b2Body* a = contact->GetFixtureA()->GetBody();
    const b2Body* b = contact->GetFixtureB()->GetBody();
    if (a == lander || b == lander) hull = true;
    for (int i = 0; i < 2; ++i)
      if (a == legs[static_cast<std::size_t>(i)] || b == legs[static_cast<std::size_t>(i)])
        legContact[static_cast<std::size_t>(i)] = true;
  }
  void EndContact(b2Contact* contact) override {
    const b2Body* a = contact->GetFixtureA()->GetBody();
    const b2Body* b = contact->GetFixtureB()->GetBody();
    for (int i = 0; i < 2; ++i)
      if (a == legs[static_cast<std::size_t>(i)] || b == legs[static_cast<std::size_t>(i)])
        legContact[static_cast<std::size_t>(i)] = false;
  }
};

struct LunarLanderWorld::Impl {
  std::optional<b2World> world;
  b2Body* moon = nullptr;
  b2Body* lander = nullptr;
  std::array<b2Body*, 2> legs{};
  LanderContactListener listener;
};

namespace {

b2Vec2 vec(double x, double y) { return {static_cast<float>(x), static_cast<float>(y)}; }

LanderBodyState stateOf(const b2Body& body) {
  const b2Vec2& p = body.GetPosition();
  const b2Vec2& v = body.GetLinearVelocity();
  return {
      .x = p.x, .y = p.y, .vx = v.x, .vy = v.y, .angle = body.GetAngle(), .angularVelocity = body.GetAngularVelocity()};
}

void setStateOf(b2Body& body, const LanderBodyState& s) {
  body.SetTransform(vec(s.x, s.y), static_cast<float>(s.angle));
  body.SetLinearVelocity(vec(s.vx, s.vy));
  body.SetAngularVelocity(static_cast<float>(s.angularVelocity));
  body.SetAwake(true);
}

}  // namespace

LunarLanderWorld::LunarLanderWorld() : m_impl(std::make_unique<Impl>()) {}
LunarLanderWorld::~LunarLanderWorld() = default;

bool LunarLanderWorld::built() const { return m_impl->world.has_value(); }

void LunarLanderWorld::build(const LanderWorldSetup& setup) {
  using namespace lunar;
  Impl& m = *m_impl;
  // 1. A fresh world (the previous one and all its bodies go).
  m.world.reset();
  m.world.emplace(vec(0.0, setup.gravity));
  b2World& world = *m.world;

  // 2. The moon: the base edge with the default fixture, then the terrain edges.
  b2BodyDef moonDef;
  m.moon = world.CreateBody(&moonDef);
  {
    b2EdgeShape base;
    base.SetTwoSided(vec(0.0, 0.0), vec(kW, 0.0));
    b2FixtureDef fixture;
    fixture.shape = &base;
    m.moon->CreateFixture(&fixture);
  }
  for (int i = 0; i < kChunks - 1; ++i) {
    const double x1 = kW / (kChunks - 1) * i, x2 = kW / (kChunks - 1) * (i + 1);
    b2EdgeShape edge;
    edge.SetTwoSided(vec(x1, setup.smoothY[static_cast<std::size_t>(i)]),
                     vec(x2, setup.smoothY[static_cast<std::size_t>(i + 1)]));
    b2FixtureDef fixture;
    fixture.shape = &edge;
    fixture.density = 0.0f;
    fixture.friction = 0.1f;
    m.moon->CreateFixture(&fixture);
  }

  // 3. The lander and its push.
  const double initialX = kW / 2, initialY = kH;
  b2BodyDef landerDef;
  landerDef.type = b2_dynamicBody;
  landerDef.position = vec(initialX, initialY);
  landerDef.angle = 0.0f;
  m.lander = world.CreateBody(&landerDef);
  {
    std::array<b2Vec2, kLanderPoly.size()> points;
    for (std::size_t k = 0; k < kLanderPoly.size(); ++k)
      points[k] = vec(kLanderPoly[k][0] / kScale, kLanderPoly[k][1] / kScale);
    b2PolygonShape hull;
    hull.Set(points.data(), static_cast<int32>(points.size()));
    b2FixtureDef fixture;
    fixture.shape = &hull;
    fixture.density = 5.0f;
    fixture.friction = 0.1f;
    fixture.restitution = 0.0f;
    fixture.filter.categoryBits = 0x0010;
    fixture.filter.maskBits = 0x001;
    m.lander->CreateFixture(&fixture);
  }
  m.lander->ApplyForceToCenter(vec(setup.forceX, setup.forceY), true);

  // 4. The legs, i = −1 (legs[0], +x side) then i = +1, each with its sprung joint.
  for (int k = 0; k < 2; ++k) {
    const int i = k == 0 ? -1 : +1;
    b2BodyDef legDef;
    legDef.type = b2_dynamicBody;
    legDef.position = vec(initialX - i * kLegAway / kScale, initialY);
    legDef.angle = static_cast<float>(i * 0.05);
    b2Body* leg = world.CreateBody(&legDef);
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(kLegW / kScale), static_cast<float>(kLegH / kScale));
    b2FixtureDef fixture;
    fixture.shape = &box;
    fixture.density = 1.0f;
    fixture.restitution = 0.0f;
    fixture.filter.categoryBits = 0x0020;
    fixture.filter.maskBits = 0x001;
    leg->CreateFixture(&fixture);

    b2RevoluteJointDef joint;
    joint.bodyA = m.lander;
    joint.bodyB = leg;
    joint.localAnchorA = vec(0.0, 0.0);
    joint.localAnchorB = vec(i * kLegAway / kScale, kLegDown / kScale);
    joint.referenceAngle = leg->GetAngle() - m.lander->GetAngle();
    joint.enableMotor = true;
    joint.enableLimit = true;
    joint.maxMotorTorque = static_cast<float>(kLegSpringTorque);
    joint.motorSpeed = static_cast<float>(+0.3 * i);
    if (i == -1) {
      joint.lowerAngle = static_cast<float>(+0.9 - 0.5);
      joint.upperAngle = static_cast<float>(+0.9);
    } else {
      joint.lowerAngle = static_cast<float>(-0.9);
      joint.upperAngle = static_cast<float>(-0.9 + 0.5);
    }
    world.CreateJoint(&joint);
    m.legs[static_cast<std::size_t>(k)] = leg;
  }

  // 5. Contacts start clear.
  m.listener = LanderContactListener();
  m.listener.lander = m.lander;
  m.listener.legs = m.legs;
  world.SetContactListener(&m.listener);
}

void LunarLanderWorld::applyForceToLander(double fx, double fy) {
  m_impl->lander->ApplyForceToCenter(vec(fx, fy), true);
}

void LunarLanderWorld::applyTorqueToLander(double torque) {
  m_impl->lander->ApplyTorque(static_cast<float>(torque), true);
}

void LunarLanderWorld::applyImpulseToLander(double ix, double iy, double px, double py) {
  m_impl->lander->ApplyLinearImpulse(vec(ix, iy), vec(px, py), true);
}

void LunarLanderWorld::step() {
  m_impl->world->Step(static_cast<float>(1.0 / lunar::kFps), lunar::kVelocityIterations, lunar::kPositionIterations);
}

LanderBodyState LunarLanderWorld::lander() const { return stateOf(*m_impl->lander); }
LanderBodyState LunarLanderWorld::leg(int i) const { return stateOf(*m_impl->legs[static_cast<std::size_t>(i)]); }
bool LunarLanderWorld::landerAwake() const { return m_impl->lander->IsAwake(); }
bool LunarLanderWorld::legContact(int i) const { return m_impl->listener.legContact[static_cast<std::size_t>(i)]; }
bool LunarLanderWorld::hullContact() const { return m_impl->listener.hull; }
double LunarLanderWorld::landerMass() const { return m_impl->lander->GetMass(); }

void LunarLanderWorld::setBodyStates(const LanderBodyState& lander, const LanderBodyState& leg0,
                                     const LanderBodyState& leg1) {
  setStateOf(*m_impl->lander, lander);
  setStateOf(*m_impl->legs[0], leg0);
  setStateOf(*m_impl->legs[1], leg1);
}

void LunarLanderWorld::setContacts(bool hull, bool leg0, bool leg1) {
  m_impl->listener.hull = hull;
  m_impl->listener.legContact = {leg0, leg1};
}

}  // namespace dojo::scenes
