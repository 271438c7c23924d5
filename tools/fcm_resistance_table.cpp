// fcm_resistance_table: FCM two-sphere resistance functions for a size ratio lambda, in the format of
// potentials/fcm_resistance_equal.table (src/core/near_field/fcm_resistance_table.h).
//
//   fcm_resistance_table LAMBDA [OUTPUT] [--samples N] [--eps-max E] [--digits D]
//
// Evaluates the closed-form FCM pair mobility in an unbounded fluid (src/core/near_field/fcm_pair_mobility.h) at N
// gaps eps in (0, E] (default 160 gaps, E = 0.8), inverts it, projects the resistance matrix onto Kim &
// Karrila's tensor forms, converts to the table's normalisation (Yeo & Maxey's), fits eq. 45 by least
// squares and writes the table (to OUTPUT, default standard output); the fit's residuals go to standard
// error, with the acceptance level of ACCEPTED_FIT_RESIDUAL. lambda = 1 gives the 22 functions of the 11
// and 12 blocks, other lambdas all 44; D decimals (default 8; 20 keeps every bit of the fit's doubles).
// pair_style fcm/lub generates the same functions itself, with the default N and E, for the ratios its
// table file lacks: a file is needed only for other fits.
// "fcm_resistance_table 1 --samples 200 --eps-max 1" reproduces Yeo & Maxey's Tables 1 and 3 (their
// fit's sampling, inferred); the default fits the range the lubrication cutoff r < 2.8 a uses.

#include "fcm_resistance_table.h"
#include "fcm_resistance_fit.h"
#include "parse_number.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace {

void usage()
{
  std::fprintf(stderr, "usage: fcm_resistance_table LAMBDA [OUTPUT] [--samples N] [--eps-max E] "
                       "[--digits D]\n");
}

}    // namespace

int main(int argc, char **argv)
{
  try {
    double lambda = 0.0, eps_max = 0.8;
    int samples = 160, digits = 8;
    std::string output;
    int positional = 0;
    for (int i = 1; i < argc; i++) {
      const std::string a = argv[i];
      if (a == "-h" || a == "--help") {
        usage();
        return 0;
      } else if (a == "--samples" && i + 1 < argc) {
        samples = static_cast<int>(fcm::parse_number(argv[++i], "--samples"));
      } else if (a == "--digits" && i + 1 < argc) {
        digits = static_cast<int>(fcm::parse_number(argv[++i], "--digits"));
      } else if (a == "--eps-max" && i + 1 < argc) {
        eps_max = fcm::parse_number(argv[++i], "--eps-max");
      } else if (positional == 0) {
        lambda = fcm::parse_number(a, "LAMBDA"), positional++;
      } else if (positional == 1) {
        output = a, positional++;
      } else {
        usage();
        return 2;
      }
    }
    if (positional == 0 || !(lambda > 0.0) || digits < 1 || digits > 30) {
      usage();
      return 2;
    }

    const fcm::FcmResistanceFit fit = fcm::fit_fcm_resistance(lambda, samples, eps_max);

    char date[16];
    const std::time_t now = std::time(nullptr);
    std::strftime(date, sizeof date, "%Y-%m-%d", std::localtime(&now));
    std::ostringstream text;
    text << "# DATE: " << date
         << " UNITS: lj CONTRIBUTOR: tools/fcm_resistance_table (FCM plugin for LAMMPS) CITATION: Yeo "
            "and Maxey, J. Comput. Phys. 229 (2010) 2401, eq. 45\n"
         << "#\n# FCM two-sphere resistance functions for lambda = a2/a1 = " << lambda
         << ", computed from the closed-form FCM pair mobility\n"
         << "# (unbounded fluid) at " << samples << " gaps in (0, " << eps_max
         << "], inverted, projected on Kim & Karrila's tensor forms and fitted by least squares:\n"
         << "#\n#   R(eps) = C0 + C1 eps + C2 eps^2 + C3 eps^3 + C4 eps^4,   eps = 2 h / (a1 + a2)\n#\n"
         << "# NAME lambda C0 C1 C2 C3 C4, normalisation of potentials/fcm_resistance_equal.table (Yeo & "
            "Maxey's: B, G by\n# 6 pi mu a^2, the M block S <- -E_inf), by a1 for blocks 11 and 12, by a2 "
            "for 21 and 22.\n";
    char line[200];
    double worst = 0.0;
    std::string worst_name;
    std::fprintf(stderr, "fcm_resistance_table: lambda %g, %d gaps in (0, %g], projection residual %.1e\n",
                 lambda, samples, eps_max, fit.max_projection_residual);
    for (size_t f = 0; f < fit.functions.size(); f++) {
      std::fprintf(stderr, "  %s max |fit - FCM| = %.2e\n", fit.functions[f].name.c_str(), fit.max_residual[f]);
      if (fit.max_residual[f] > worst) worst = fit.max_residual[f], worst_name = fit.functions[f].name;
    }
    std::snprintf(line, sizeof line, "# Fit: max |fit - FCM| over the gaps = %.2e (%s)\n#\n", worst,
                  worst_name.c_str());
    text << line;
    fcm::FcmResistanceTable(fit.functions).write(text, digits);
    std::fprintf(stderr, "fcm_resistance_table: max residual of the fit %.2e (%s), acceptance level %.0e\n",
                 worst, worst_name.c_str(), fcm::ACCEPTED_FIT_RESIDUAL);

    if (output.empty()) {
      std::cout << text.str();
    } else {
      std::ofstream out(output);
      out << text.str();
      if (!out) throw std::runtime_error("cannot write '" + output + "'");
    }
    return 0;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "fcm_resistance_table: %s\n", e.what());
    return 1;
  }
}
