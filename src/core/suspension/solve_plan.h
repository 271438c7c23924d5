/* What a solve needs, decided from the scene ("leave out what the scene does not need"). The fix states
   the facts of its scene; decide() turns them into the parts of the solve to run and the reasons, which
   the fix writes to the log. */

#ifndef FCM_SOLVE_PLAN_H
#define FCM_SOLVE_PLAN_H

#include <string>
#include <vector>

namespace fcm {

struct SceneFacts {
  bool stresslet_requested = true;       // the user's "stresslet yes|no"
  bool imposed_strain = false;           // E_inf != 0 (flow keyword or a deforming box)
  bool any_force = true;                 // some particle carries a non-zero force
  bool any_torque = true;                // some particle carries a non-zero torque
  bool lubrication_requested = false;    // pair_style fcm/lub with lubrication on
  int near_pairs = 0;                    // pairs within its cutoff
};

struct SolvePlan {
  bool stresslets = true;               // the rigidity constraint of eq. 11 by the PCG of eq. 33
  bool forces = true;                   // spread the monopoles
  bool torques = true;                  // spread the antisymmetric dipoles (eq. 10)
  bool lubrication = false;             // the coupled PCG of eq. 43 with the pair corrections
  std::vector<std::string> left_out;    // one line per part left out, with its reason

  static SolvePlan decide(const SceneFacts &facts);
};

}    // namespace fcm

#endif
