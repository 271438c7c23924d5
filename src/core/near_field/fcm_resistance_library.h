/* The FCM resistance functions of eq. 45 (Yeo & Maxey 2010, section 3.1) for every size ratio a run
   meets: the table file's where it has them (the paper's Tables 1 and 3 for lambda = 1, verbatim, or any
   ratio the user supplies), and otherwise the quartics fitted in memory to the closed-form FCM pair
   mobility (fcm_resistance_fit.h), the functions tools/fcm_resistance_table writes for that ratio.

   A ratio and its inverse are one pair seen from either sphere: one set of 44 functions serves both
   through J&O's parity rule (FcmResistanceTable::pair_functions), and a generated set is fitted at the
   ratio >= 1, the big radius over the small one, as "fcm_resistance_table LAMBDA" would be run. Ratios
   match to 1e-5 relative (same_size_ratio), as in a table.

   The fit is deterministic: ranks that ask for the same ratios hold the same functions. The callers
   ask alike on every rank (LubricationModel: the canonical near pairs; pair fcm/lub: the gathered
   radii), so that an error here is thrown on every rank.

   Cost of a generated ratio: one fit, about 25 ms (70 ms measured on a loaded 2-core machine), against
   about twice that for the exact series of the same ratio (153 ms under the same load,
   resistance_exact.h), which LubricationModel sets up for every ratio whatever the source of its FCM
   functions (doc/stability.md, section 3). */

#ifndef FCM_FCM_RESISTANCE_LIBRARY_H
#define FCM_FCM_RESISTANCE_LIBRARY_H

#include "fcm_resistance_table.h"

#include <map>
#include <string>
#include <vector>

namespace fcm {

class FcmResistanceLibrary {
 public:
  // Where the functions of one ratio came from.
  struct Ratio {
    double lambda = 1.0;       // >= 1: the big radius over the small one
    bool generated = false;    // false: from the table file
    double residual = 0.0;     // generated: the fit's max |fit - FCM| (ACCEPTED_FIT_RESIDUAL)
    std::string worst;         // generated: the function of that residual
    double seconds = 0.0;      // generated: the fit's wall-clock time
  };

  // The file's functions (source: its name, for messages). A table converts to a library that has
  // generated nothing yet.
  FcmResistanceLibrary(FcmResistanceTable file = {}, std::string source = "the table");

  // The 44 functions of lambda = a2/a1, fitted on first use when the file has none of them. Throws
  // std::invalid_argument when the file holds some but not all of them (one source per ratio), and
  // what fit_fcm_resistance throws for a lambda that is not positive and finite.
  FcmPairFunctions pair_functions(double lambda);

  // The ratios resolved so far, in the order of first use.
  const std::vector<Ratio> &ratios() const { return ratios_; }
  // The ratios resolved since the last call, for the log (the pair style logs those of its init, fix
  // fcm those a solve meets later).
  std::vector<Ratio> take_new();
  // For the log: e.g. "from FILE: 1; generated (fit residual max |fit - FCM|, acceptance 2e-3): 1.4
  // (1.12e-03 X12A) in 0.025 s"; more than 8 generated ratios are summarised by their range and
  // largest residual. Empty for none.
  std::string describe(const std::vector<Ratio> &ratios) const;
  const std::string &source() const { return source_; }

 private:
  FcmResistanceTable file_;
  std::string source_;
  std::map<double, FcmResistanceTable> generated_;    // by ratio >= 1
  std::vector<Ratio> ratios_;
  size_t taken_ = 0;    // ratios_[0 ... taken_) went to the log

  const Ratio *find(double ratio) const;
  const FcmResistanceTable *find_generated(double ratio) const;
  void check_complete_or_absent(double lambda) const;
};

}    // namespace fcm

#endif
