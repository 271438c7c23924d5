/* The neighbor skin a moving suspension needs. LAMMPS rebuilds its pair lists once an atom has moved
   more than the trigger distance since the last build, and with a deforming box it shrinks the trigger
   by the two largest displacements of the box's 8 corners (Neighbor::check_distance):
       trigger = (skin - (d_1 + d_2)) / 2.
   Over k steps of length dt an atom moves at most k dt v_max and the corners at most k dt c_1, k dt c_2
   (c_1 >= c_2 the two largest corner speeds), so the list stays valid without a rebuild for k steps when
       skin >= k dt (2 v_max + c_1 + c_2).
   A rebuild at the first check after the last build (k = max(every, delay)) is what LAMMPS counts as a
   dangerous build.
   Brownian motion adds displacements with no bound but their distribution: over k steps each component
   of a sphere's is Gaussian with variance 2 D_0 k dt (D_0 = kT / (6 pi mu a), the isolated sphere's,
   which bounds the hindered one), so two spheres approach by more than 2 x 5 sqrt(2 D_0 k dt) in k steps
   with a probability below 1e-6 per pair and component: that is the Brownian share of the skin. */

#ifndef FCM_NEIGHBOR_SKIN_H
#define FCM_NEIGHBOR_SKIN_H

namespace fcm {

// The speeds of the 8 corners lo + H lambda (lambda in {0,1}^3) of a box deforming at h_rate (LAMMPS's
// Voigt order xx yy zz yz xz xy) with its corner lo moving at lo_rate: the largest two, c[0] >= c[1].
void fastest_corners(const double h_rate[6], const double lo_rate[3], double c[2]);

// The skin above for k steps; throws std::invalid_argument unless dt > 0, k >= 1 and the speeds are
// finite and non-negative.
double skin_for_steps(int k, double dt, double v_max, const double corner_speed[2]);

// The Brownian share above for k steps at diffusivity D_0 (0: none); the same checks, and D_0 >= 0.
double brownian_skin(int k, double dt, double diffusivity);

}    // namespace fcm

#endif
