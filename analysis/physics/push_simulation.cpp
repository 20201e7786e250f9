#include "analysis/physics/push_simulation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <box2d/box2d.h>

#include "analysis/physics/feet.h"
#include "analysis/pose.h"
#include "geometry/polygon.h"
#include "geometry/velocity.h"

namespace pushcert {

namespace {

constexpr double kMaxSteps = 1e7;

void check_options(const PushSimulationOptions& o) {
  auto positive = [](double x, const char* name) {
    if (!(x > 0) || !std::isfinite(x))
      throw std::invalid_argument(std::string("simulation options: ") + name + " must be positive and finite");
  };
  positive(o.time_step, "time_step");
  positive(o.speed, "speed");
  positive(o.slider_size, "slider_size");
  positive(o.slider_mass, "slider_mass");
  positive(o.normal_load, "normal_load");
  positive(o.foot_mass_fraction, "foot_mass_fraction");
  positive(o.stuck_tolerance, "stuck_tolerance");
  if (!std::isfinite(o.engine_start)) throw std::invalid_argument("simulation options: engine_start must be finite");
  if (!(o.ramp_time >= 0) || !std::isfinite(o.ramp_time))
    throw std::invalid_argument("simulation options: ramp_time must be >= 0 and finite");
  if (o.velocity_iterations < 1 || o.position_iterations < 1)
    throw std::invalid_argument("simulation options: the solver iterations must be at least 1");
  if (o.max_frames < 2) throw std::invalid_argument("simulation options: max_frames must be at least 2");
}

// The pusher's progress along its path: twist time (the exact twist's own parameter)
// after t seconds, for a time scale k (twist time per second) reached over a linear
// ramp of ramp seconds, so that the push starts without an impulse.
double twist_time(double t, double k, double ramp) {
  if (t < ramp) return k * t * t / (2 * ramp);
  return k * (t - ramp / 2);
}
double twist_rate(double t, double k, double ramp) { return t < ramp ? k * t / ramp : k; }

struct Dbl2 {
  double x = 0, y = 0;
};
Dbl2 operator+(Dbl2 a, Dbl2 b) { return {a.x + b.x, a.y + b.y}; }
Dbl2 operator-(Dbl2 a, Dbl2 b) { return {a.x - b.x, a.y - b.y}; }
Dbl2 operator*(double s, Dbl2 a) { return {s * a.x, s * a.y}; }
double dot(Dbl2 a, Dbl2 b) { return a.x * b.x + a.y * b.y; }
double norm(Dbl2 a) { return std::hypot(a.x, a.y); }
Dbl2 rot(double th, Dbl2 a) {
  const double c = std::cos(th), s = std::sin(th);
  return {c * a.x - s * a.y, s * a.x + c * a.y};
}
Dbl2 approx(const Vec2& p, double scale) { return {scale * to_double(p.x), scale * to_double(p.y)}; }

b2PolygonShape quad(Dbl2 p, Dbl2 q, Dbl2 r, Dbl2 s) {
  const b2Vec2 pts[4] = {b2Vec2(static_cast<float>(p.x), static_cast<float>(p.y)),
                         b2Vec2(static_cast<float>(q.x), static_cast<float>(q.y)),
                         b2Vec2(static_cast<float>(r.x), static_cast<float>(r.y)),
                         b2Vec2(static_cast<float>(s.x), static_cast<float>(s.y))};
  b2PolygonShape shape;
  shape.Set(pts, 4);
  return shape;
}

// The polar moment of the slider polygon's area about the slider-frame origin, per
// unit area (m^2): the slider's radius of gyration squared for a uniform density.
double gyration_squared(const std::vector<Vec2>& vertices, double scale) {
  double area2 = 0, moment12 = 0;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Dbl2 p = approx(vertices[i], scale), q = approx(vertices[(i + 1) % vertices.size()], scale);
    const double cr = p.x * q.y - q.x * p.y;
    area2 += cr;
    moment12 += cr * (p.x * p.x + p.x * q.x + q.x * q.x + p.y * p.y + p.y * q.y + q.y * q.y);
  }
  return (moment12 / 12) / (area2 / 2);
}

}  // namespace

// The package's version from CMake: the library's own b2_version of Box2D 2.4.1 still
// reads 2.4.0.
std::string engine_version() { return std::string("Box2D ") + PUSHCERT_BOX2D_VERSION; }

Rational default_push_distance(const Slider& slider) {
  const BoundingBox box = bounding_box(slider.vertices());
  return std::max(box.xhi - box.xlo, box.yhi - box.ylo);
}

PushSimulation simulate_push(const Case& c, std::size_t contact, const Vec3& v, const std::vector<PointMass>& feet,
                             const Rational& mu_support, const Rational& distance,
                             const PushSimulationOptions& options) {
  check_options(options);
  if (contact >= c.contacts.size())
    throw std::invalid_argument("contact: index " + std::to_string(contact) + " is not a contact of the case");
  const ContactSpec& spec = c.contacts[contact];
  if (spec.type != ContactSpec::Type::kLine)
    throw std::invalid_argument("contact: '" + spec.id + "' is not a line contact");
  if (sign(v.x) == 0 && sign(v.y) == 0 && sign(v.z) == 0)
    throw std::invalid_argument("direction: the zero twist is not a direction");
  if (sign(mu_support) <= 0) throw std::invalid_argument("mu_support: " + to_string(mu_support) + " is not positive");
  if (sign(distance) <= 0) throw std::invalid_argument("distance: " + to_string(distance) + " is not positive");
  validate_feet(c.slider, feet);

  // Scale: the slider's larger bounding-box side becomes slider_size metres.
  const BoundingBox box = bounding_box(c.slider.vertices());
  const double extent = std::max(to_double(box.xhi - box.xlo), to_double(box.yhi - box.ylo));
  const double s = options.slider_size / extent;
  const LineContact& line = spec.line;
  const Dbl2 a = approx(line.a, s), b = approx(line.b, s);
  const double length = norm(b - a);
  const Dbl2 tangent = (1 / length) * (b - a);
  const Dbl2 normal{-tangent.y, tangent.x};  // perp(b - a), into the slider
  if (length < 4 * b2_linearSlop)
    throw std::invalid_argument("contact: '" + spec.id + "' is " + std::to_string(length) +
                                " m long at this scale, too short for the engine (it welds points closer than " +
                                std::to_string(b2_linearSlop) + " m)");

  // The time scale: the faster contact end point moves at `speed`.
  const Vec2 ua = point_velocity(v, line.a), ub = point_velocity(v, line.b);
  const double umax = std::max(std::hypot(to_double(ua.x), to_double(ua.y)), std::hypot(to_double(ub.x), to_double(ub.y)));
  if (!(umax > 0)) throw std::invalid_argument("direction: the contact's end points do not move");
  const double k = options.speed / (s * umax);  // twist time per second
  const double path = to_double(distance);
  // Past the ramp the end point covers speed * (t - ramp/2); within it speed t^2/(2 ramp).
  const double cruise = path * s / options.speed;
  const double duration = cruise >= options.ramp_time / 2 ? cruise + options.ramp_time / 2
                                                          : std::sqrt(2 * options.ramp_time * cruise);
  const double step_count = std::ceil(duration / options.time_step);
  if (step_count > kMaxSteps)
    throw std::invalid_argument("distance: " + to_string(distance) + " takes more than 10^7 steps of " +
                                std::to_string(options.time_step) + " s");
  const std::size_t steps = static_cast<std::size_t>(step_count);
  const double vx = to_double(v.x) * s, vy = to_double(v.y) * s, w = to_double(v.z);

  // The world: the table (static), the slider, its feet and the pusher.
  b2World world(b2Vec2(0, 0));
  world.SetAllowSleeping(false);
  world.SetContinuousPhysics(false);
  const float mu = static_cast<float>(to_double(c.mu));

  b2BodyDef ground_def;
  b2Body* ground = world.CreateBody(&ground_def);

  b2BodyDef slider_def;
  slider_def.type = b2_dynamicBody;
  b2Body* slider = world.CreateBody(&slider_def);
  const float r = b2_polygonRadius;
  // The cores are set back along the normal by the skin radius, so the skins meet on
  // the contact segment, and keep the segment's full length, so the manifold points
  // are its end points.
  const double depth = std::max(0.25 * length, 8.0 * r);
  {
    const double back = options.contact_on_segment ? r : 0;
    const b2PolygonShape shape = quad(a + back * normal, b + back * normal, b + depth * normal, a + depth * normal);
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.density = 0;
    fd.friction = mu;
    fd.restitution = 0;
    slider->CreateFixture(&fd);
    b2MassData mass;
    mass.mass = static_cast<float>(options.slider_mass);
    mass.center.SetZero();
    mass.I = static_cast<float>(options.slider_mass * gyration_squared(c.slider.vertices(), s));
    slider->SetMassData(&mass);
  }

  b2BodyDef pusher_def;
  pusher_def.type = b2_kinematicBody;
  b2Body* pusher = world.CreateBody(&pusher_def);
  // The pusher starts pressed into the slider by a small fraction of the engine's
  // allowed penetration (b2_linearSlop), so that the contact exists from the first step.
  const double overlap = 0.02 * b2_linearSlop;
  {
    // Without the set-back the pusher's skin touches the slider's, both outside the
    // segment.
    const double front = overlap - (options.contact_on_segment ? r : 2 * r);
    const b2PolygonShape shape = quad(a + front * normal, b + front * normal, b - depth * normal, a - depth * normal);
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.friction = mu;
    fd.restitution = 0;
    pusher->CreateFixture(&fd);
  }

  const std::size_t n = feet.size();
  std::vector<b2Body*> foot_bodies;
  std::vector<b2FrictionJoint*> frictions;
  std::vector<b2Vec2> foot_points;  // in the slider body's frame
  Eigen::VectorXd caps(static_cast<Eigen::Index>(n));
  const double mu_s = to_double(mu_support);
  double total_weight = 0;
  for (const PointMass& f : feet) total_weight += to_double(f.weight);
  for (std::size_t i = 0; i < n; ++i) {
    const Dbl2 p = approx(feet[i].at, s);
    const b2Vec2 at(static_cast<float>(p.x), static_cast<float>(p.y));
    b2Body* foot = slider;
    if (options.foot_bodies) {
      b2BodyDef fd;
      fd.type = b2_dynamicBody;
      fd.position = at;
      fd.fixedRotation = true;
      foot = world.CreateBody(&fd);
      b2MassData mass;
      const double share = options.foot_mass_by_load ? to_double(feet[i].weight) / total_weight : 1.0;
      mass.mass = static_cast<float>(options.foot_mass_fraction * options.slider_mass * share);
      mass.center.SetZero();
      mass.I = 0;
      foot->SetMassData(&mass);
      b2RevoluteJointDef pin;
      pin.Initialize(slider, foot, at);
      world.CreateJoint(&pin);
    }
    b2FrictionJointDef drag;
    drag.Initialize(foot, ground, at);
    caps[static_cast<Eigen::Index>(i)] = mu_s * to_double(feet[i].weight) / total_weight * options.normal_load;
    drag.maxForce = static_cast<float>(caps[static_cast<Eigen::Index>(i)]);
    drag.maxTorque = 0;
    frictions.push_back(static_cast<b2FrictionJoint*>(world.CreateJoint(&drag)));
    foot_bodies.push_back(foot);
    foot_points.push_back(at);
  }

  // Frames: every stride-th step and the last.
  const std::size_t stride = std::max<std::size_t>(1, (steps + options.max_frames - 2) / (options.max_frames - 1));
  const std::size_t frames = steps / stride + 1 + (steps % stride != 0 ? 1 : 0);
  PushSimulation out;
  PushTrajectory& tr = out.trajectory;
  const Eigen::Index F = static_cast<Eigen::Index>(frames), N2 = static_cast<Eigen::Index>(2 * n);
  tr.time = Eigen::VectorXd::Zero(F);
  tr.slider_pose = Eigen::MatrixX3d::Zero(F, 3);
  tr.pusher_pose = Eigen::MatrixX3d::Zero(F, 3);
  tr.distance = Eigen::VectorXd::Zero(F);
  tr.slip = Eigen::VectorXd::Zero(F);
  tr.rotation = Eigen::VectorXd::Zero(F);
  tr.separation = Eigen::VectorXd::Zero(F);
  tr.foot_force = Eigen::MatrixXd::Zero(F, N2);
  tr.foot_velocity = Eigen::MatrixXd::Zero(F, N2);
  tr.foot_force_cap = caps;
  tr.contact_force = Eigen::MatrixX4d::Zero(F, 4);

  const Dbl2 mid = 0.5 * (a + b);
  // world (metres) = engine coordinates + offset
  Dbl2 offset{-static_cast<double>(static_cast<float>(options.engine_start)),
              -static_cast<double>(static_cast<float>(options.engine_start))};
  if (options.engine_start != 0) world.ShiftOrigin(b2Vec2(static_cast<float>(offset.x), static_cast<float>(offset.y)));
  Dbl2 last_velocity;
  const double capacity = mu_s * options.normal_load;
  Eigen::Index frame = 1;
  const float h = static_cast<float>(options.time_step);
  std::size_t done = steps;
  // The pusher's exact pose at the start of each step: the end pose of the step before.
  Pose p_start = integrate(Pose{}, v, twist_time(0, k, options.ramp_time));
  for (std::size_t i = 0; i < steps; ++i) {
    const double t0 = static_cast<double>(i) * options.time_step;
    if (options.rebase_origin) {
      const b2Vec2 o = slider->GetPosition();
      world.ShiftOrigin(o);
      offset = offset + Dbl2{o.x, o.y};
    }
    const Pose p0 = p_start;
    const Dbl2 p0_m = Dbl2{p0.x * s, p0.y * s} - offset;
    pusher->SetTransform(b2Vec2(static_cast<float>(p0_m.x), static_cast<float>(p0_m.y)),
                         static_cast<float>(p0.theta));
    const double rate = twist_rate(t0, k, options.ramp_time);
    const Dbl2 lin = rot(p0.theta, Dbl2{vx * rate, vy * rate});
    pusher->SetLinearVelocity(b2Vec2(static_cast<float>(lin.x), static_cast<float>(lin.y)));
    pusher->SetAngularVelocity(static_cast<float>(w * rate));
    world.Step(h, options.velocity_iterations, options.position_iterations);

    // The slider seen from the pusher's exact pose at the end of the step.
    const double t1 = static_cast<double>(i + 1) * options.time_step;
    const Pose p1 = integrate(Pose{}, v, twist_time(t1, k, options.ramp_time));
    p_start = p1;
    const b2Vec2 sp = slider->GetPosition();
    const Dbl2 slider_m = Dbl2{sp.x, sp.y} + offset;
    const double theta = slider->GetAngle();
    const double dtheta = theta - p1.theta;
    const Dbl2 rel = rot(-p1.theta, slider_m - Dbl2{p1.x * s, p1.y * s});
    double drift = 0, separation = 0;
    for (const Dbl2& e : {a, b}) {
      const Dbl2 d = rel + rot(dtheta, e) - e;
      drift = std::max(drift, norm(d));
      separation = std::max(separation, dot(d, normal));
    }
    const double slip = dot(rel + rot(dtheta, mid) - mid, tangent);
    out.max_drift = std::max(out.max_drift, drift);
    out.max_separation = std::max(out.max_separation, separation);
    out.max_slip = std::max(out.max_slip, std::abs(slip));
    out.max_rotation = std::max(out.max_rotation, std::abs(dtheta));
    const b2Vec2 sv = slider->GetLinearVelocity();
    const Dbl2 velocity{sv.x, sv.y};
    out.inertia_ratio =
        std::max(out.inertia_ratio, options.slider_mass * norm(velocity - last_velocity) / options.time_step / capacity);
    last_velocity = velocity;

    const bool last = i + 1 == steps || (options.stop_when_slipped && out.max_drift > options.stuck_tolerance);
    if ((i + 1) % stride == 0 || last) {
      tr.time[frame] = t1;
      tr.slider_pose.row(frame) << slider_m.x / s, slider_m.y / s, theta;
      tr.pusher_pose.row(frame) << p1.x, p1.y, p1.theta;
      tr.distance[frame] = twist_time(t1, k, options.ramp_time) * umax;
      tr.slip[frame] = slip / s;
      tr.rotation[frame] = dtheta;
      tr.separation[frame] = separation / s;
      const float inv_h = 1 / h;
      for (std::size_t j = 0; j < n; ++j) {
        const b2Vec2 f = -frictions[j]->GetReactionForce(inv_h);  // on the foot; the joint reports it on the table
        const b2Vec2 u = foot_bodies[j]->GetLinearVelocityFromLocalPoint(
            options.foot_bodies ? b2Vec2(0, 0) : foot_points[j]);
        const Eigen::Index col = static_cast<Eigen::Index>(2 * j);
        tr.foot_force(frame, col) = f.x;
        tr.foot_force(frame, col + 1) = f.y;
        tr.foot_velocity(frame, col) = u.x;
        tr.foot_velocity(frame, col + 1) = u.y;
      }
      for (const b2ContactEdge* e = slider->GetContactList(); e; e = e->next) {
        if (!e->contact->IsTouching()) continue;
        const b2Manifold* m = e->contact->GetManifold();
        b2WorldManifold wm;
        e->contact->GetWorldManifold(&wm);
        // The manifold's normal points from fixture A to B; the force on the slider is
        // along +normal when the slider is B.
        const float to_slider = e->contact->GetFixtureB()->GetBody() == slider ? 1.0f : -1.0f;
        const b2Vec2 n_w = to_slider * wm.normal, t_w(-n_w.y, n_w.x);  // Box2D's tangent: cross(normal, 1)
        for (int k = 0; k < m->pointCount; ++k) {
          const b2Vec2 at = slider->GetLocalPoint(wm.points[k]);
          const Dbl2 p{at.x, at.y};
          const int end = norm(p - a) <= norm(p - b) ? 0 : 2;
          const b2Vec2 f = inv_h * (m->points[k].normalImpulse * n_w + m->points[k].tangentImpulse * t_w);
          const b2Vec2 n_s = slider->GetLocalVector(f);
          tr.contact_force(frame, end) += dot(Dbl2{n_s.x, n_s.y}, normal);
          tr.contact_force(frame, end + 1) += dot(Dbl2{n_s.x, n_s.y}, tangent);
        }
      }
      ++frame;
    }
    if (last) {
      done = i + 1;
      break;
    }
  }
  if (frame < F) {  // stopped early: the frames simulated
    tr.time.conservativeResize(frame);
    tr.slider_pose.conservativeResize(frame, 3);
    tr.pusher_pose.conservativeResize(frame, 3);
    tr.distance.conservativeResize(frame);
    tr.slip.conservativeResize(frame);
    tr.rotation.conservativeResize(frame);
    tr.separation.conservativeResize(frame);
    tr.foot_force.conservativeResize(frame, N2);
    tr.foot_velocity.conservativeResize(frame, N2);
    tr.contact_force.conservativeResize(frame, 4);
  }
  out.scale = s;
  out.tolerance = options.stuck_tolerance / s;
  out.stuck = out.max_drift <= options.stuck_tolerance;
  out.max_drift /= s;
  out.max_slip /= s;
  out.max_separation /= s;
  out.duration = static_cast<double>(done) * options.time_step;
  out.steps = done;
  out.distance = twist_time(out.duration, k, options.ramp_time) * umax;
  out.feet = feet;
  return out;
}

}  // namespace pushcert
