/* FCM two-sphere resistance functions as polynomials in the gap (Yeo & Maxey 2010, section 3.1, eq. 45,
   Tables 1 and 3): the file format, its parser and writer, and the lookup of one pair's functions at
   run time. The generator that computes them from the closed-form FCM pair mobility is
   fcm_resistance_fit.h, apart from the run-time code.

   File (LAMMPS potential-file layout, e.g. potentials/fcm_resistance_equal.table): '#' starts a
   comment (the first line carries DATE: and UNITS:), blank lines are skipped, and each other line is

     NAME lambda C0 C1 C2 C3 C4        R(eps) = C0 + C1 eps + C2 eps^2 + C3 eps^3 + C4 eps^4

   NAME = X, Y or Z; the block 11, 12, 21 or 22; the letter A, B, C, G, H or M (X11A ... Z22M);
   lambda = a2/a1; eps = 2 h / (a1 + a2) with h = r - a1 - a2 the surface gap (for equal spheres the
   paper's a eps = r - 2a); the fit range is 0 < eps <= 0.8.

   Normalisation (the paper's, found from its numbers: see tests/core/test_fcm_resistance_table.cpp).
   The functions are the blocks of the FCM resistance R = (M^FCM)^-1 of pair_tensors.h,
   (F, T, S) = R (V - V_inf, Omega - Omega_inf, -E_inf), in Kim & Karrila's tensor forms, divided by
   A: 6 pi mu a, B: 6 pi mu a^2, C: 8 pi mu a^3, G: 6 pi mu a^2, H: 8 pi mu a^3, M: (20/3) pi mu a^3,
   a = a1 for the 11 and 12 blocks, a2 for 21 and 22. Against Kim & Karrila (resistance_exact.h,
   pair_tensors.h) that is: B and G scalars 2/3 of K&K's (6 pi instead of 4 pi, as the paper's
   formulas below eq. 44 write), and the M scalars of the opposite sign (the S <- -E_inf block of R is
   -M_KK); A, C, H are K&K's. kim_karrila_factor() gives the factor. */

#ifndef FCM_FCM_RESISTANCE_TABLE_H
#define FCM_FCM_RESISTANCE_TABLE_H

#include "resistance_scalars.h"

#include <array>
#include <iosfwd>
#include <string>
#include <vector>

namespace fcm {

// Size ratios match to 1e-5 relative: tables written with 6 digits (0.333333) still serve radii 1 and
// 3, and the functions change by about as little as the ratio over such a difference.
bool same_size_ratio(double a, double b);

// One function of the table.
struct ResistancePolynomial {
  std::string name;    // X11A ... Z22M
  double lambda = 1.0;
  std::array<double, 5> c{};
  double operator()(double eps) const
  {
    return c[0] + eps * (c[1] + eps * (c[2] + eps * (c[3] + eps * c[4])));
  }
};

// The 22 names of the 11 and 12 blocks in the order of the paper's Tables 1 and 3 (X11A, X12A, X11C,
// X12C, X11G, X12G, Y11A, ... , Z11M, Z12M); block "21" or "22" gives the same list for those blocks.
std::vector<std::string> fcm_resistance_names(const std::string &block_a = "11",
                                              const std::string &block_b = "12");

// table value * factor = Kim & Karrila's scalar: 3/2 for YB, XG, YG; -1 for XM, YM, ZM; 1 otherwise.
// Throws std::invalid_argument for a name that is not X/Y/Z + 11/12/21/22 + A/B/C/G/H/M.
double kim_karrila_factor(const std::string &name);

// The Kim & Karrila scalar of p that function `name` tabulates (same exceptions).
double kim_karrila_scalar(const PairResistance &p, const std::string &name);

// The 44 functions of a pair at one lambda, looked up once (FcmResistanceTable::pair_functions), so that
// evaluating them is 44 quartics: the lubrication corrections of every pair and step use this.
class FcmPairFunctions {
 public:
  // All four blocks at eps in Kim & Karrila's normalisation (for assemble_resistance).
  PairResistance evaluate(double eps) const;

 private:
  friend class FcmResistanceTable;
  std::array<ResistancePolynomial, 44> functions_{};    // 11 block + field (resistance_scalars.h)
  std::array<double, 44> factor_{};    // table -> Kim & Karrila, times the parity rule's sign
};

class FcmResistanceTable {
 public:
  FcmResistanceTable() = default;
  explicit FcmResistanceTable(std::vector<ResistancePolynomial> functions);

  // Throws std::runtime_error naming the file (and line) when it cannot be read or a line is malformed
  // (wrong field count, not a number, unknown name, the same name and lambda twice).
  static FcmResistanceTable read(const std::string &path);
  static FcmResistanceTable parse(std::istream &in, const std::string &source);

  const std::vector<ResistancePolynomial> &functions() const { return functions_; }
  bool contains(const std::string &name, double lambda = 1.0) const;
  // Throws std::out_of_range naming the function when it is absent. Lambdas match to 1e-5 relative.
  const ResistancePolynomial &function(const std::string &name, double lambda = 1.0) const;
  double evaluate(const std::string &name, double eps, double lambda = 1.0) const
  {
    return function(name, lambda)(eps);
  }

  /* All four blocks at eps in Kim & Karrila's normalisation (for assemble_resistance): each block's
     functions at lambda, or else J&O's parity rule applied to the mirror block at 1/lambda (which is
     all a lambda = 1 table needs for its 21 and 22 blocks, and lets a table for 2 serve 0.5). Throws
     std::out_of_range when a function is missing both ways. */
  PairResistance kim_karrila_pair(double eps, double lambda = 1.0) const
  {
    return pair_functions(lambda).evaluate(eps);
  }
  // The functions kim_karrila_pair() evaluates, resolved for this lambda (same exceptions).
  FcmPairFunctions pair_functions(double lambda) const;

  // The function lines (no comments), one per function, in the stored order.
  void write(std::ostream &out, int digits = 8) const;

 private:
  std::vector<ResistancePolynomial> functions_;
};

}    // namespace fcm

#endif
