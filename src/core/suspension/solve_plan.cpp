#include "solve_plan.h"

namespace fcm {

SolvePlan SolvePlan::decide(const SceneFacts &f)
{
  SolvePlan p;
  // Without an imposed strain the stresslets are still needed for the particles' mutual rigidity; only
  // the user can trade that accuracy for speed. An imposed strain always needs them.
  p.stresslets = f.stresslet_requested || f.imposed_strain;
  if (!p.stresslets)
    p.left_out.emplace_back(
        "stresslets (no imposed strain and 'stresslet no'): particles do not resist "
        "the strain they induce on each other; one mobility apply per step");
  p.forces = f.any_force;
  if (!p.forces) p.left_out.emplace_back("force monopoles (every force is zero)");
  p.lubrication = f.lubrication_requested && f.near_pairs > 0;
  if (f.lubrication_requested && !p.lubrication)
    p.left_out.emplace_back(
        "lubrication corrections (no pair within the cutoff): the solve is FCM's alone");
  p.torques = f.any_torque;
  if (!p.torques) p.left_out.emplace_back("torque dipoles (every torque is zero)");
  return p;
}

}    // namespace fcm
