// ODE world of the embedded server (physics_world.h). Surface parameters per contact pair are in
// surfaceFor(); their sources are in sim_params.h and docs/simulation.md.

#include "sim/physics_world.h"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace scorpius::sim {
namespace {

enum class GeomKind : std::uint32_t { Ground = 0, Goal = 1, Net = 2, Ball = 3, Agent = 4 };

// Geom data encodes its kind and, for agents, the slot: no pointers to keep alive.
void* encode(GeomKind kind, std::size_t slot = 0) {
  // NOLINTNEXTLINE(performance-no-int-to-ptr): ODE's user data is a void*; never dereferenced
  return reinterpret_cast<void*>((static_cast<std::uintptr_t>(slot) << 3) |
                                 static_cast<std::uintptr_t>(kind));
}
GeomKind kindOf(dGeomID g) {
  return static_cast<GeomKind>(reinterpret_cast<std::uintptr_t>(dGeomGetData(g)) & 7U);
}
std::size_t slotOf(dGeomID g) {
  return reinterpret_cast<std::uintptr_t>(dGeomGetData(g)) >> 3;
}
std::uintptr_t sortKey(dGeomID g) {
  return reinterpret_cast<std::uintptr_t>(dGeomGetData(g));
}

struct Found {
  dContactGeom geom;
  std::uintptr_t keyA, keyB;
  int index;
};

struct CollideContext {
  std::vector<Found>* found;
};

void nearCallback(void* data, dGeomID a, dGeomID b) {
  if (dGeomGetBody(a) == nullptr && dGeomGetBody(b) == nullptr) return;
  if (sortKey(a) > sortKey(b)) std::swap(a, b);
  dContactGeom contacts[4];
  const int n = dCollide(a, b, 4, contacts, sizeof(dContactGeom));
  auto* ctx = static_cast<CollideContext*>(data);
  for (int i = 0; i < n; ++i) ctx->found->push_back({contacts[i], sortKey(a), sortKey(b), i});
}

}  // namespace

struct PhysicsWorld::Impl {
  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contacts = nullptr;
  dBodyID ball = nullptr;
  std::vector<dBodyID> agents;  // by slot; nullptr without a body
  std::vector<Found> found;

  void buildGoal(const SimParams& p, double sign) {
    const auto& f = p.field;
    const double pr = p.goal.postRadius_m, t = p.goal.netThickness_m;
    const double line = sign * f.halfLength(), hw = f.goalWidth_m / 2, h = f.goalHeight_m;
    for (double side : {-1.0, 1.0}) {
      dGeomID post = dCreateCylinder(space, pr, h + pr);
      dGeomSetPosition(post, line + sign * pr, side * (hw + pr), (h + pr) / 2);
      dGeomSetData(post, encode(GeomKind::Goal));
    }
    dGeomID bar = dCreateCylinder(space, pr, f.goalWidth_m + 4 * pr);
    dMatrix3 r;
    dRFromAxisAndAngle(r, 1, 0, 0, M_PI / 2);  // cylinder axis z -> y
    dGeomSetRotation(bar, r);
    dGeomSetPosition(bar, line + sign * pr, 0, h + pr);
    dGeomSetData(bar, encode(GeomKind::Goal));
    const double d = f.goalDepth_m;
    auto net = [&](double lx, double ly, double lz, double x, double y, double z) {
      dGeomID g = dCreateBox(space, lx, ly, lz);
      dGeomSetPosition(g, x, y, z);
      dGeomSetData(g, encode(GeomKind::Net));
    };
    net(t, f.goalWidth_m, h, line + sign * (d + t / 2), 0, h / 2);
    net(d, t, h, line + sign * d / 2, hw + 2 * pr, h / 2);
    net(d, t, h, line + sign * d / 2, -(hw + 2 * pr), h / 2);
    net(d, f.goalWidth_m, t, line + sign * d / 2, 0, h + t / 2);
  }

  explicit Impl(const SimParams& p) {
    dInitODE2(0);
    dAllocateODEDataForThread(dAllocateMaskAll);
    world = dWorldCreate();
    dWorldSetGravity(world, 0, 0, -p.world.gravity_mps2);
    dWorldSetCFM(world, p.world.worldCfm);
    dWorldSetAutoDisableFlag(world, 0);  // never freeze resting bodies (section 5.5.2)
    space = dSimpleSpaceCreate(nullptr);
    contacts = dJointGroupCreate(0);
    dGeomID ground = dCreatePlane(space, 0, 0, 1, 0);
    dGeomSetData(ground, encode(GeomKind::Ground));
    buildGoal(p, -1);
    buildGoal(p, 1);
    ball = dBodyCreate(world);
    dMass m;
    dMassSetSphereTotal(&m, p.ball.mass_kg, p.ball.radius_m);
    dBodySetMass(ball, &m);
    dGeomID bg = dCreateSphere(space, p.ball.radius_m);
    dGeomSetBody(bg, ball);
    dGeomSetData(bg, encode(GeomKind::Ball));
  }

  ~Impl() {
    dJointGroupDestroy(contacts);
    dSpaceDestroy(space);  // destroys its geoms
    dWorldDestroy(world);
    dCloseODE();
  }

  // Bodies are (re)created in slot order whenever the set of bodies changes, so the order ODE
  // keeps them in depends only on which slots have a body, not on the history of joins.
  void syncAgents(const SimParams& p, const SimState& s) {
    bool same = agents.size() == s.agents.size();
    for (std::size_t i = 0; same && i < s.agents.size(); ++i) {
      same = (agents[i] != nullptr) == (s.agents[i].connected && s.agents[i].hasBody);
    }
    if (same) return;
    for (dBodyID& b : agents) {
      if (!b) continue;
      dGeomDestroy(dBodyGetFirstGeom(b));
      dBodyDestroy(b);
      b = nullptr;
    }
    agents.assign(s.agents.size(), nullptr);
    for (std::size_t i = 0; i < s.agents.size(); ++i) {
      if (!(s.agents[i].connected && s.agents[i].hasBody)) continue;
      agents[i] = dBodyCreate(world);
      dMass m;
      dMassSetSphereTotal(&m, p.agent.mass_kg, p.agent.radius_m);
      dBodySetMass(agents[i], &m);
      dGeomID g = dCreateSphere(space, p.agent.radius_m);
      dGeomSetBody(g, agents[i]);
      dGeomSetData(g, encode(GeomKind::Agent, i));
    }
  }

  void loadState(const SimState& s) {
    const auto& b = s.ball;
    dBodySetPosition(ball, b.pos_m.x(), b.pos_m.y(), b.pos_m.z());
    const dQuaternion q = {b.quat_wxyz[0], b.quat_wxyz[1], b.quat_wxyz[2], b.quat_wxyz[3]};
    dBodySetQuaternion(ball, q);
    dBodySetLinearVel(ball, b.vel_mps.x(), b.vel_mps.y(), b.vel_mps.z());
    dBodySetAngularVel(ball, b.angVel_radps.x(), b.angVel_radps.y(), b.angVel_radps.z());
    const dQuaternion identity = {1, 0, 0, 0};
    for (std::size_t i = 0; i < agents.size(); ++i) {
      if (!agents[i]) continue;
      const auto& a = s.agents[i];
      dBodySetPosition(agents[i], a.pos_m.x(), a.pos_m.y(), a.pos_m.z());
      dBodySetQuaternion(agents[i], identity);
      dBodySetLinearVel(agents[i], a.vel_mps.x(), a.vel_mps.y(), a.vel_mps.z());
      dBodySetAngularVel(agents[i], 0, 0, 0);
    }
  }

  // What this cycle's effectors ask for, settled once per cycle however many sub-steps it
  // takes: the kick's step counter and the drive's battery cost run on cycles.
  struct CycleForces {
    bool kicking = false;
    std::vector<char> driving;  // by slot
  };
  CycleForces cycleForces;

  // Fills `f` (kept by the caller, so its vector is not reallocated every cycle).
  void settleEffectors(const SimParams& p, SimState& s, CycleForces& f) const {
    auto& b = s.ball;
    f.kicking = b.kick.stepsLeft > 0;
    if (f.kicking) --b.kick.stepsLeft;
    const auto& drive = p.profile.drive;
    const double maxZ = p.profile.effectorRadius_m + drive.maxHeightAboveRadius_m;
    f.driving.assign(agents.size(), 0);
    for (std::size_t i = 0; i < agents.size(); ++i) {
      if (!agents[i]) continue;
      auto& a = s.agents[i];
      const double cost = drive.batteryPerPowerStep * a.drive_N.norm() /
                          (p.agent.mass_kg * drive.accelPerPower_mps2);
      if (a.pos_m.z() <= maxZ && a.drive_N.squaredNorm() > 0 && a.battery >= cost) {
        f.driving[i] = 1;
        a.battery -= cost;
      }
    }
  }

  // Drags and damping from the bodies' current velocities (at the cycle's start they are the
  // state's), then the effectors' forces; ODE clears them after every dWorldStep.
  void applyForces(const SimParams& p, const SimState& s, const CycleForces& f) {
    const dReal* v = dBodyGetLinearVel(ball);
    const dReal* w = dBodyGetAngularVel(ball);
    const double drag = p.ball.linearDrag_Nspm, spin = p.ball.angularDrag_Nmsprad;
    dBodyAddForce(ball, -drag * v[0], -drag * v[1], -drag * v[2]);
    dBodyAddTorque(ball, -spin * w[0], -spin * w[1], -spin * w[2]);
    if (f.kicking) {
      const auto& k = s.ball.kick;
      dBodyAddForce(ball, k.force_N.x(), k.force_N.y(), k.force_N.z());
      dBodyAddTorque(ball, k.torque_Nm.x(), k.torque_Nm.y(), k.torque_Nm.z());
    }
    const double damping = p.agent.mass_kg * p.profile.drive.damping_per_s;
    for (std::size_t i = 0; i < agents.size(); ++i) {
      if (!agents[i]) continue;
      const dReal* av = dBodyGetLinearVel(agents[i]);
      dBodyAddForce(agents[i], -damping * av[0], -damping * av[1], 0);
      const auto& d = s.agents[i].drive_N;
      if (f.driving[i]) dBodyAddForce(agents[i], d.x(), d.y(), d.z());
    }
  }

  dSurfaceParameters surfaceFor(const SimParams& p, GeomKind a, GeomKind b) const {
    dSurfaceParameters s{};
    s.mode = dContactSoftERP | dContactSoftCFM;
    const bool withBall = a == GeomKind::Ball || b == GeomKind::Ball;
    if (withBall) {
      const bool agent = a == GeomKind::Agent || b == GeomKind::Agent;
      const bool net = a == GeomKind::Net || b == GeomKind::Net;
      s.mode |= dContactBounce;
      const bool frame = net || a == GeomKind::Goal || b == GeomKind::Goal;
      // ODE's default infinite friction, as the server (ball-physics 1), except on the goal
      // frame: a ball pressed into a post while on the ground cannot leave it without its post
      // contact sliding up or down, so with infinite friction there it never moves again.
      s.mu = agent ? 0.0 : frame ? p.goal.ballFriction : dInfinity;
      s.bounce = net ? p.goal.netBounce : p.ball.bounce;
      s.bounce_vel = p.ball.bounceMinVel_mps;
      s.soft_erp = p.ball.softErp;
      s.soft_cfm = p.ball.softCfm;
    } else {  // agents slide on the ground and on each other: drive is the only traction
      s.mu = 0.0;
      s.soft_erp = p.agent.groundSoftErp;
      s.soft_cfm = p.agent.groundSoftCfm;
    }
    return s;
  }

  // Appends the slots whose sphere touched the ball (unsorted).
  void collideAndStep(const SimParams& p, double dt, std::vector<AgentSlot>& touched) {
    found.clear();
    CollideContext ctx{&found};
    dSpaceCollide(space, &ctx, &nearCallback);
    std::sort(found.begin(), found.end(), [](const Found& x, const Found& y) {
      if (x.keyA != y.keyA) return x.keyA < y.keyA;
      if (x.keyB != y.keyB) return x.keyB < y.keyB;
      return x.index < y.index;
    });
    for (const Found& f : found) {
      const GeomKind ka = kindOf(f.geom.g1), kb = kindOf(f.geom.g2);
      dContact c{};
      c.surface = surfaceFor(p, ka, kb);
      c.geom = f.geom;
      dJointID j = dJointCreateContact(world, contacts, &c);
      dJointAttach(j, dGeomGetBody(f.geom.g1), dGeomGetBody(f.geom.g2));
      if (ka == GeomKind::Ball && kb == GeomKind::Agent) touched.push_back(slotOf(f.geom.g2));
      if (kb == GeomKind::Ball && ka == GeomKind::Agent) touched.push_back(slotOf(f.geom.g1));
    }
    dWorldStep(world, dt);
    dJointGroupEmpty(contacts);
  }

  void storeState(SimState& s) const {
    auto v3 = [](const dReal* v) { return Eigen::Vector3d(v[0], v[1], v[2]); };
    auto& b = s.ball;
    b.pos_m = v3(dBodyGetPosition(ball));
    b.vel_mps = v3(dBodyGetLinearVel(ball));
    b.angVel_radps = v3(dBodyGetAngularVel(ball));
    const dReal* q = dBodyGetQuaternion(ball);
    b.quat_wxyz = Eigen::Vector4d(q[0], q[1], q[2], q[3]);
    for (std::size_t i = 0; i < agents.size(); ++i) {
      if (!agents[i]) continue;
      s.agents[i].pos_m = v3(dBodyGetPosition(agents[i]));
      s.agents[i].vel_mps = v3(dBodyGetLinearVel(agents[i]));
    }
  }
};

PhysicsWorld::PhysicsWorld(const SimParams& params) : impl_(std::make_unique<Impl>(params)) {}
PhysicsWorld::~PhysicsWorld() = default;

std::vector<AgentSlot> PhysicsWorld::step(const SimParams& params, SimState& state) {
  thread_local bool threadReady = false;  // ODE wants its per-thread data in each thread
  if (!threadReady) threadReady = dAllocateODEDataForThread(dAllocateMaskAll) != 0;
  impl_->syncAgents(params, state);
  impl_->loadState(state);
  impl_->settleEffectors(params, state, impl_->cycleForces);
  const int n = ballSubsteps(params, state.ball);
  std::vector<AgentSlot> touched;
  for (int k = 0; k < n; ++k) {
    impl_->applyForces(params, state, impl_->cycleForces);
    impl_->collideAndStep(params, params.world.cycle_s / n, touched);
  }
  impl_->storeState(state);
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  return touched;
}

int ballSubsteps(const SimParams& p, const BallBody& ball) {
  const double travel = ball.vel_mps.norm() * p.world.cycle_s;
  if (travel <= p.ball.radius_m) return 1;
  // The frame's reach from the goal line: the posts and bar (2 post radii) plus the ball, and
  // anything the ball can cover in this cycle.
  const double reach = 2 * p.goal.postRadius_m + p.ball.radius_m + travel;
  const Eigen::Vector3d& b = ball.pos_m;
  const bool nearFrame = std::abs(b.x()) >= p.field.halfLength() - reach &&
                         std::abs(b.y()) <= p.field.goalWidth_m / 2 + reach &&
                         b.z() <= p.field.goalHeight_m + reach;
  if (!nearFrame) return 1;
  return std::min(kMaxBallSubsteps, static_cast<int>(std::ceil(travel / p.ball.radius_m)));
}

PhysicsCache::PhysicsCache() = default;
PhysicsCache::~PhysicsCache() = default;
PhysicsCache::PhysicsCache(const PhysicsCache&) {}
PhysicsCache& PhysicsCache::operator=(const PhysicsCache& other) {
  if (this != &other) world_.reset();
  return *this;
}
PhysicsCache::PhysicsCache(PhysicsCache&&) noexcept = default;
PhysicsCache& PhysicsCache::operator=(PhysicsCache&&) noexcept = default;

PhysicsWorld& PhysicsCache::world(const SimParams& params) {
  if (!world_) world_ = std::make_unique<PhysicsWorld>(params);
  return *world_;
}

}  // namespace scorpius::sim
