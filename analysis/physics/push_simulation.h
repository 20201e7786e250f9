#pragma once
// A push simulated by a physics engine that nobody here wrote (Box2D 2.4.1), to hold
// the model's verdicts against it (docs/simulate.md).
//
// Top-down, gravity 0. The slider is a rigid body with its mass center at the COF;
// it rests on feet (analysis/physics/feet.h), each foot a small point-mass body pinned
// to the slider by a revolute joint and dragged over the static table by a friction
// joint whose force is capped by mu_support times the foot's load (its weight times
// the total normal load). The friction joint sits on the point-mass foot, not on the
// slider, because on a body with rotational inertia it settles on a force along
// -K^-1 u (K its effective mass matrix) instead of Coulomb's -u/|u|. The pusher is a
// kinematic body whose face is the contact segment; its pose follows the commanded
// twist in closed form from the exact direction, and the engine's world origin is
// moved onto the slider every step so that float32 positions stay small. Both bodies'
// polygon skins are kept, but their cores are set back along the contact normal by the
// skin radius and not shortened along the contact, so that the engine's two manifold
// points lie on the contact's end points: Box2D's line contact is then the paper's,
// two point contacts with Coulomb friction at the segment's ends.
//
// Units: the case's lengths are scaled so that the slider's larger bounding-box side is
// `slider_size` metres; the push runs at `speed` m/s at the faster of the contact's two
// end points. Every length this returns is in case units again.

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "analysis/adversary/support_distribution.h"
#include "analysis/case.h"
#include "geometry/exact.h"

namespace pushcert {

/// The engine's calibration (docs/simulate.md holds the measurements behind each
/// default). Fixed before any campaign runs: a disagreement with the theory is a
/// finding, never a reason to change these.
struct PushSimulationOptions {
  double time_step = 1.0 / 200;      ///< s
  int velocity_iterations = 20;      ///< Box2D's velocity solver iterations per step
  int position_iterations = 5;       ///< Box2D's position solver iterations per step
  double speed = 0.05;               ///< m/s, of the faster contact end point
  /// s: the pusher reaches `speed` over a linear ramp this long (the path is the
  /// commanded one; only its timing changes), so the push starts without an impulse.
  double ramp_time = 1.0;
  double slider_size = 1.5;          ///< m, the slider's larger bounding-box side
  double slider_mass = 1.0;          ///< kg (inertia only: the loads come from normal_load)
  double normal_load = 9.81;         ///< N, the total normal force on the feet
  /// With foot_mass_by_load, the feet's total mass as a fraction of slider_mass, shared
  /// in proportion to their loads; else each foot body's mass as that fraction.
  double foot_mass_fraction = 0.05;
  /// Whether the feet's masses are shared by load (then the slider's and the feet's
  /// mass center is the COF, and every foot's friction joint reaches its cap in the same
  /// number of solver iterations), or equal.
  bool foot_mass_by_load = true;
  /// m: a push is stuck when both contact end points stay within this distance of
  /// where the rigid stuck motion puts them, at every step.
  double stuck_tolerance = 1e-3;
  /// The engine set-ups that the defaults replace, kept to measure what each does
  /// (docs/simulate.md, "What the set-up fixes"); off them the engine departs from the
  /// model, so verdicts are meant with the defaults only.
  /// Each foot's friction joint on a point-mass foot body pinned to the slider (true),
  /// or on the slider itself at the foot (false: its force follows -K^-1 u, not -u).
  bool foot_bodies = true;
  /// The cores set back so the skins meet on the contact segment (true), or the
  /// polygons drawn at the true geometry with Box2D's skin outside them (false: the
  /// contact points lie the skin radius outside the segment, off the contact line).
  bool contact_on_segment = true;
  /// The engine's origin moved onto the slider every step (true), or left where it is.
  bool rebase_origin = true;
  /// m: where the slider starts in the engine's coordinates, along both axes (the
  /// world frame of the result is unaffected); far from 0 it shows float32's rounding
  /// when the origin is not rebased.
  double engine_start = 0;
  /// Trajectory frames kept (at least 2: the start and the end; steps between frames
  /// are simulated and measured but not stored).
  std::size_t max_frames = 400;
  /// Whether the push ends at the first step whose drift exceeds stuck_tolerance: the
  /// verdict "slipped" is final there (stuck is decided on the largest drift over the
  /// whole push), so a campaign that needs only the verdict saves the rest of the push.
  /// The maxima and the trajectory then cover the push up to that step.
  bool stop_when_slipped = false;
};

/// The trajectory at its frames (F rows, one per kept step, the first at t = 0), in
/// the world frame of the case: the slider frame at t = 0, case units, radians.
/// Relative quantities compare the slider with the rigid stuck motion (the slider
/// carried along by the pusher): the slider's pose seen from the pusher.
struct PushTrajectory {
  Eigen::VectorXd time;             ///< F: s
  Eigen::MatrixX3d slider_pose;     ///< F x 3: (x, y, theta) of the slider frame; (x, y) is the COF's path
  Eigen::MatrixX3d pusher_pose;     ///< F x 3: (x, y, theta) of the pusher, the rigid stuck motion
  Eigen::VectorXd distance;         ///< F: path length of the faster contact end point so far
  Eigen::VectorXd slip;             ///< F: tangential displacement of the contact's midpoint along b - a
  Eigen::VectorXd rotation;         ///< F: slider angle minus pusher angle
  Eigen::VectorXd separation;       ///< F: the larger end point's displacement away from the pusher
  Eigen::MatrixXd foot_force;       ///< F x 2n: foot k's friction force (fx, fy) in columns 2k, 2k+1 (N)
  Eigen::MatrixXd foot_velocity;    ///< F x 2n: foot k's velocity over the table (m/s)
  Eigen::VectorXd foot_force_cap;   ///< n: mu_support times each foot's load (N)
  /// F x 4: the pusher's force on the slider at the engine's manifold points, the one
  /// nearer the contact's end a first: (normal, tangential) at a, then at b (N; normal
  /// along the contact normal into the slider, tangential along b - a); zero where the
  /// engine has no point. The accumulated impulses of the step over the time step.
  Eigen::MatrixX4d contact_force;
};

/// What a simulation found.
struct PushSimulation {
  bool stuck = false;        ///< every step within stuck_tolerance of the rigid stuck motion
  double max_slip = 0;       ///< case units: largest |slip| over the push (every step)
  double max_rotation = 0;   ///< rad: largest |rotation|
  double max_separation = 0; ///< case units: largest separation (0 if the contact never opened)
  double max_drift = 0;      ///< case units: largest end point displacement, what stuck is decided on
  double tolerance = 0;      ///< case units: stuck_tolerance converted
  double scale = 0;          ///< metres per case unit
  double duration = 0;       ///< s of simulated time
  std::size_t steps = 0;
  /// Case units: how far the faster contact end point travelled in the steps simulated
  /// (the whole push distance unless stop_when_slipped ended it early).
  double distance = 0;
  /// Largest ratio over the steps of the slider's inertial force (mass times the
  /// acceleration of its mass center) to the feet's total friction capacity: how far
  /// from quasi-static the push ran.
  double inertia_ratio = 0;
  std::vector<PointMass> feet;  ///< slider frame, as given
  PushTrajectory trajectory;
};

/// The engine and the version of the library linked: "Box2D 2.4.1".
std::string engine_version();

/// The push distance the command line and the campaign default to: the slider's larger
/// bounding-box side (case units), exact.
Rational default_push_distance(const Slider& slider);

/// Simulates pushing `c`'s line contact `contact` (an index into c.contacts) with the
/// pusher twist direction `v` (slider frame; only its direction counts) until the
/// faster contact end point has travelled `distance` (case units), the slider resting
/// on `feet` (slider frame, validated by validate_feet) with support friction
/// `mu_support`. The pusher-slider friction is c.mu. Deterministic: the same input
/// gives the same result bit for bit (one thread, the engine's own arithmetic).
/// Throws std::invalid_argument naming the argument and the reason: a contact that is
/// not a line contact, v zero, feet not admissible, mu_support or distance not
/// positive, options out of range, or more than 10^7 steps.
PushSimulation simulate_push(const Case& c, std::size_t contact, const Vec3& v, const std::vector<PointMass>& feet,
                             const Rational& mu_support, const Rational& distance,
                             const PushSimulationOptions& options = {});

}  // namespace pushcert
