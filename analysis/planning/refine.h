#pragma once
// Section 4.5: reaching the goal configuration itself, not only its neighbourhood.
// Back up along a found plan to a configuration from which one stable push (a constant
// twist from the pusher's usable set, not only an extremal one) reaches the goal; the
// usable sets have nonempty interior for Stable, so such a configuration exists near the
// goal (not for the car, whose set is planar).

#include <string>

#include "analysis/planning/search.h"

namespace pushcert {

/// The outcome of a goal refinement.
struct GoalRefinement {
  bool refined = false;
  Plan plan;                 ///< the refined plan (the input plan when not refined)
  long backed_up_steps = 0;  ///< steps of the input plan replaced by the final push
  double landing_error = 0;  ///< largest of position and angle error at the goal
  std::string reason;        ///< why not, when not refined
};

/// Backs up along `plan` (found by `planner`), at most `max_back_steps` steps, trying at
/// each step boundary, from the end backwards, the one constant push of each usable
/// contact that carries the slider to the goal pose: the unique rotation (either sense)
/// or translation; its direction is rationalised exactly and accepted only if it lies
/// in the contact's usable cone (exact membership) and its sweep is certified free
/// (collision.h). The first success replaces the tail. Contact changes follow the
/// scene's cost (none when c is infinite).
GoalRefinement refine_to_goal(const Planner& planner, const Plan& plan, long max_back_steps = 200);

}  // namespace pushcert
