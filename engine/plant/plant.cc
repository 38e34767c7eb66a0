#include "engine/plant/plant.h"
#include "engine/common/assert.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include <btBulletDynamicsCommon.h>
#include <Eigen/Geometry>

#include "engine/plant/remus100_model.h"

namespace auvsim {
namespace {

// Advances exactly n fixed substeps. stepSimulation(n*h, n, h) derives the substep count from a
// floating-point time accumulator (int(t/h)), which can yield n-1 steps and carry a remainder;
// this keeps the same per-substep work (pre-tick callback, integration) without that hazard.
class FixedStepWorld : public btDiscreteDynamicsWorld {
 public:
  using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;
  void StepFixed(int substeps, btScalar h) {
    for (int i = 0; i < substeps; ++i) internalSingleStepSimulation(h);
    clearForces();
  }
};

Mat3 ToEigenMatrix(const btMatrix3x3& m) {
  Mat3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  }
  return r;
}
btMatrix3x3 ToBulletMatrix(const Mat3& m) {
  return btMatrix3x3(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1),
                     m(2, 2));
}
Vec3 ToEigenVector(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }
btVector3 ToBulletVector(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }

// zyx Euler (phi, theta, psi) -> body-to-NED rotation Rz(psi) Ry(theta) Rx(phi).
Mat3 RotationFromEuler(const Vec3& e) {
  const double cf = std::cos(e[0]), sf = std::sin(e[0]);
  const double ct = std::cos(e[1]), st = std::sin(e[1]);
  const double cp = std::cos(e[2]), sp = std::sin(e[2]);
  Mat3 r;
  r << cp * ct, -sp * cf + cp * st * sf, sp * sf + cp * cf * st,  //
      sp * ct, cp * cf + sf * st * sp, -cp * sf + st * sp * cf,   //
      -st, ct * sf, ct * cf;
  return r;
}
Vec3 EulerFromRotation(const Mat3& r) {
  return Vec3(std::atan2(r(2, 1), r(2, 2)), -std::asin(std::clamp(r(2, 0), -1.0, 1.0)),
              std::atan2(r(1, 0), r(0, 0)));
}

double Clamp(double x, double lo, double hi) { return std::min(std::max(x, lo), hi); }

void AssertLimit(const LimitSpec& l, const char* name) {
  AUVSIM_ASSERT(
      l.min <= l.max && std::isfinite(l.min) && std::isfinite(l.max) && l.rate >= 0.0,
      std::string("the loader checked the ") + name + " limits (finite min <= max, rate >= 0)");
}

}  // namespace

struct Plant::Impl {
  Impl(const VehicleSpec& vehicle, const EnvironmentSpec& environment, const PhysicsSpec& physics,
       unsigned seed);
  ~Impl();

  static void PreTick(btDynamicsWorld* world, btScalar h);
  void UpdateActuators();
  void UpdateCurrent();
  void ApplyDynamics();
  // World-frame velocity at the current full step (Bullet's is staggered by half a step).
  void FullStepVelocity(Vec3* linear, Vec3* angular) const;

  Remus100Model model;
  ActuationSpec actuation;
  bool fully_actuated;
  double h;
  long long substeps_done = 0;

  Eigen::VectorXd command;  // clamped targets
  ActuatorValues applied;

  Vec3 current_mean;
  double gm_decay = 0.0, gm_drive = 0.0;  // exact first-order Gauss-Markov discretisation
  Vec3 current_gm = Vec3::Zero();
  std::mt19937_64 rng;
  std::normal_distribution<double> normal{0.0, 1.0};

  double body_mass;
  Vec3 body_inertia;
  bool staggered = false;  // Bullet's velocity is V(t + h/2) once the first substep has run
  Vec3 linear_accel = Vec3::Zero();  // world-frame accelerations of the last substep
  Vec3 angular_accel = Vec3::Zero();

  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  FixedStepWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  btCapsuleShapeX hull_capsule;
  btCompoundShape hull{false, 1};
  std::unique_ptr<btRigidBody> body;
};

Plant::Impl::Impl(const VehicleSpec& vehicle, const EnvironmentSpec& environment,
                  const PhysicsSpec& physics, unsigned seed)
    : model(WithPayload(vehicle.coefficients, vehicle.payload_fraction), environment.water_density,
            vehicle.actuation.propeller_torque),
      actuation(vehicle.actuation),
      fully_actuated(vehicle.actuation.kind == "fully_actuated"),
      h(1.0 / physics.rate),
      current_mean(environment.current.velocity),
      rng(seed),
      hull_capsule(vehicle.hull.diameter / 2,
                   std::max(vehicle.hull.length - vehicle.hull.diameter, 0.0)) {
  // The loader validated the spec; these are its guarantees the plant relies on.
  AUVSIM_ASSERT(physics.rate > 0.0 && std::isfinite(physics.rate),
                "the loader checked physics.rate is positive and finite");
  AUVSIM_ASSERT(fully_actuated || actuation.kind == "underactuated",
                "the loader checked vehicle.actuation.kind is a known kind");
  AUVSIM_ASSERT(current_mean.allFinite(), "the loader checked the current is finite");
  if (fully_actuated) {
    AUVSIM_ASSERT((actuation.tau_min.array() <= actuation.tau_max.array()).all(),
                  "the loader checked tau_min <= tau_max");
    command = Vec6::Zero().cwiseMax(actuation.tau_min).cwiseMin(actuation.tau_max);
    applied.tau = command;
  } else {
    AssertLimit(actuation.thrust, "thrust");
    AssertLimit(actuation.rudder, "rudder");
    AssertLimit(actuation.stern, "stern");
    command = Eigen::Vector3d(Clamp(0.0, actuation.thrust.min, actuation.thrust.max),
                              Clamp(0.0, actuation.rudder.min, actuation.rudder.max),
                              Clamp(0.0, actuation.stern.min, actuation.stern.max));
    applied.thrust = command[0];
    applied.rudder = command[1];
    applied.stern = command[2];
  }

  const GaussMarkovSpec& gm = environment.current.gauss_markov;
  if (gm.time_constant > 0.0 && gm.sigma > 0.0) {
    gm_decay = std::exp(-h / gm.time_constant);
    gm_drive = gm.sigma * std::sqrt(1.0 - gm_decay * gm_decay);
    // Start in the stationary distribution so the process statistics do not depend on time.
    for (int i = 0; i < 3; ++i) current_gm[i] = gm.sigma * normal(rng);
  }

  // Bullet only integrates: its mass and inertia are arbitrary positive numbers because the
  // applied wrench is computed from them (see ApplyDynamics).
  body_mass = model.mass();
  body_inertia = Vec3(model.coefficients().Ixx, model.coefficients().Iyy, model.coefficients().Izz);

  btTransform hull_offset;
  hull_offset.setIdentity();
  hull_offset.setOrigin(btVector3(vehicle.hull.center_offset, 0, 0));
  hull.addChildShape(hull_offset, &hull_capsule);

  const VehicleState initial = vehicle.initial.ToState();
  AUVSIM_ASSERT(ToVec12(initial).allFinite(), "the loader checked the initial state is finite");
  const Mat3 rotation = RotationFromEuler(initial.euler);
  btTransform start(ToBulletMatrix(rotation), ToBulletVector(initial.position));
  btRigidBody::btRigidBodyConstructionInfo info(body_mass, nullptr, &hull,
                                                ToBulletVector(body_inertia));
  info.m_startWorldTransform = start;
  info.m_linearDamping = 0.0;
  info.m_angularDamping = 0.0;
  info.m_friction = 0.0;
  body = std::make_unique<btRigidBody>(info);
  body->setFlags(0);  // no gyroscopic term: omega x I omega is part of our own equations
  body->setActivationState(DISABLE_DEACTIVATION);
  body->setLinearVelocity(ToBulletVector(rotation * initial.nu.head<3>()));
  body->setAngularVelocity(ToBulletVector(rotation * initial.nu.tail<3>()));

  world.setGravity(btVector3(0, 0, 0));  // weight and buoyancy are in the model's restoring forces
  world.addRigidBody(body.get());
  world.setInternalTickCallback(&Impl::PreTick, this, true);
}

Plant::Impl::~Impl() { world.removeRigidBody(body.get()); }

void Plant::Impl::PreTick(btDynamicsWorld* world, btScalar /*h*/) {
  auto* self = static_cast<Impl*>(world->getWorldUserInfo());
  self->body->clearForces();
  self->UpdateActuators();
  self->UpdateCurrent();
  self->ApplyDynamics();
  ++self->substeps_done;
}

void Plant::Impl::UpdateActuators() {
  if (fully_actuated) {
    applied.tau = command;
    return;
  }
  auto track = [this](double* value, double target, const LimitSpec& limit) {
    if (limit.rate > 0.0) {
      const double step = limit.rate * h;
      *value += Clamp(target - *value, -step, step);
    } else {
      *value = target;
    }
    *value = Clamp(*value, limit.min, limit.max);
  };
  track(&applied.thrust, command[0], actuation.thrust);
  track(&applied.rudder, command[1], actuation.rudder);
  track(&applied.stern, command[2], actuation.stern);
}

void Plant::Impl::UpdateCurrent() {
  if (gm_drive == 0.0) return;
  for (int i = 0; i < 3; ++i) current_gm[i] = gm_decay * current_gm[i] + gm_drive * normal(rng);
}

// Added mass without the explicit-acceleration trap: applying -M_A * a_prev as a force makes the
// per-substep update v+ = v + h (F - M_A a_prev) / m, an explicit recursion with gain -M_A/m on the
// acceleration; with Yvd/m = 1.16 (Mqd/Iyy = 1.41) that gain exceeds 1 and the iteration diverges.
// Instead we solve the full 6x6 system M nu_dot = F here, then give Bullet the wrench that makes
// its own velocity update on its rigid-body mass produce exactly that acceleration:
//   linear:  d(R v)/dt = R (v_dot + omega x v)  =>  F_w = m_b R (v_dot + omega x v)
//   angular: d(R omega)/dt = R omega_dot         =>  T_w = I_w R omega_dot = R I_b omega_dot
// (gyroscopic flags off, so Bullet adds nothing to omega).
//
// Second order in time: Bullet's semi-implicit Euler (v += h a; x += h v) is first order, which
// over a 60 s open-loop turn of this unstable vehicle costs ~1 deg of attitude at 200 Hz. We
// therefore let Bullet's velocity stand for the half-step velocity V(t + h/2) (leapfrog: kick with
// a(t), drift with V(t + h/2), which is the midpoint rule for position and, through Bullet's
// exponential-map quaternion update, for attitude). The model is evaluated at the full-step
// velocity V(t) = V(t - h/2) + h/2 a(t - h), an O(h^2) estimate, so the global error is O(h^2).
// The first substep kicks by h/2 only, which starts the staggering from the exact initial state.
void Plant::Impl::ApplyDynamics() {
  const btTransform& transform = body->getCenterOfMassTransform();
  const Mat3 rotation = ToEigenMatrix(transform.getBasis());
  Vec3 linear_velocity, angular_velocity;
  FullStepVelocity(&linear_velocity, &angular_velocity);
  Vec6 nu;
  nu.head<3>() = rotation.transpose() * linear_velocity;
  nu.tail<3>() = rotation.transpose() * angular_velocity;
  const Vec3 euler = EulerFromRotation(rotation);
  const Vec3 current_body = rotation.transpose() * (current_mean + current_gm);

  const Vec6 nu_dot = model.Accelerations(nu, euler, current_body, applied);
  linear_accel = rotation * (nu_dot.head<3>() + nu.tail<3>().cross(nu.head<3>()));
  angular_accel = rotation * nu_dot.tail<3>();
  const double kick = staggered ? 1.0 : 0.5;
  staggered = true;
  body->applyCentralForce(ToBulletVector(kick * body_mass * linear_accel));
  body->applyTorque(
      ToBulletVector(kick * (rotation * body_inertia.cwiseProduct(nu_dot.tail<3>()))));
}

void Plant::Impl::FullStepVelocity(Vec3* linear, Vec3* angular) const {
  *linear = ToEigenVector(body->getLinearVelocity());
  *angular = ToEigenVector(body->getAngularVelocity());
  if (staggered) {
    *linear += (0.5 * h) * linear_accel;
    *angular += (0.5 * h) * angular_accel;
  }
}

Plant::Plant(const VehicleSpec& vehicle, const EnvironmentSpec& environment,
             const PhysicsSpec& physics, unsigned seed)
    : impl_(std::make_unique<Impl>(vehicle, environment, physics, seed)) {}

Plant::~Plant() = default;

void Plant::SetCommand(const Eigen::VectorXd& command) {
  Impl& s = *impl_;
  if (command.size() != s.command.size()) {
    throw std::invalid_argument("Plant::SetCommand: expected " + std::to_string(s.command.size()) +
                                " inputs, got " + std::to_string(command.size()));
  }
  if (!command.allFinite()) throw std::invalid_argument("Plant::SetCommand: non-finite input");
  if (s.fully_actuated) {
    s.command = command.cwiseMax(s.actuation.tau_min).cwiseMin(s.actuation.tau_max);
  } else {
    s.command[0] = Clamp(command[0], s.actuation.thrust.min, s.actuation.thrust.max);
    s.command[1] = Clamp(command[1], s.actuation.rudder.min, s.actuation.rudder.max);
    s.command[2] = Clamp(command[2], s.actuation.stern.min, s.actuation.stern.max);
  }
}

void Plant::Advance(int substeps, const std::function<void()>& after_each) {
  if (substeps < 0) throw std::invalid_argument("Plant::Advance: negative substep count");
  if (!after_each) {
    impl_->world.StepFixed(substeps, impl_->h);
    return;
  }
  for (int i = 0; i < substeps; ++i) {
    impl_->world.StepFixed(1, impl_->h);
    after_each();
  }
}

double Plant::time() const { return static_cast<double>(impl_->substeps_done) * impl_->h; }

double Plant::substep() const { return impl_->h; }

VehicleState Plant::State() const {
  const Impl& s = *impl_;
  const btTransform& transform = s.body->getCenterOfMassTransform();
  const Mat3 rotation = ToEigenMatrix(transform.getBasis());
  Vec3 linear_velocity, angular_velocity;
  s.FullStepVelocity(&linear_velocity, &angular_velocity);
  VehicleState state;
  state.position = ToEigenVector(transform.getOrigin());
  state.euler = EulerFromRotation(rotation);
  state.nu.head<3>() = rotation.transpose() * linear_velocity;
  state.nu.tail<3>() = rotation.transpose() * angular_velocity;
  return state;
}

Eigen::VectorXd Plant::Actuators() const {
  const Impl& s = *impl_;
  if (s.fully_actuated) return s.applied.tau;
  return Eigen::Vector3d(s.applied.thrust, s.applied.rudder, s.applied.stern);
}

Vec3 Plant::Current() const { return impl_->current_mean + impl_->current_gm; }

}  // namespace auvsim
