#include "fcm_resistance_library.h"

#include "fcm_resistance_fit.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

namespace fcm {

FcmResistanceLibrary::FcmResistanceLibrary(FcmResistanceTable file, std::string source) :
    file_(std::move(file)), source_(std::move(source))
{
}

const FcmResistanceLibrary::Ratio *FcmResistanceLibrary::find(double ratio) const
{
  for (const Ratio &r : ratios_)
    if (same_size_ratio(r.lambda, ratio)) return &r;
  return nullptr;
}

const FcmResistanceTable *FcmResistanceLibrary::find_generated(double ratio) const
{
  auto it = generated_.lower_bound(ratio * (1.0 - 1e-5));
  if (it != generated_.end() && same_size_ratio(it->first, ratio)) return &it->second;
  return nullptr;
}

// one source per ratio: a file that holds some of a ratio's functions must hold all of them
void FcmResistanceLibrary::check_complete_or_absent(double lambda) const
{
  int held = 0;
  for (const ResistancePolynomial &p : file_.functions())
    if (same_size_ratio(p.lambda, lambda) || same_size_ratio(p.lambda, 1.0 / lambda)) held++;
  if (held == 0) return;
  std::string missing;
  try {
    file_.pair_functions(lambda);
  } catch (const std::out_of_range &e) {
    missing = e.what();
  }
  auto number = [](double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.10g", v);
    return std::string(text);
  };
  char ratio[32];
  std::snprintf(ratio, sizeof ratio, "%.15g", lambda >= 1.0 ? lambda : 1.0 / lambda);
  throw std::invalid_argument(source_ + " holds " + std::to_string(held) +
                              " functions at size ratio " + number(lambda) +
                              " or its inverse but not all (" + missing +
                              "): give all 44 of the ratio (build/tools/fcm_resistance_table " +
                              ratio + " writes them) or none (they are then generated)");
}

FcmPairFunctions FcmResistanceLibrary::pair_functions(double lambda)
{
  if (!(std::isfinite(lambda) && lambda > 0.0))
    throw std::invalid_argument(
        "FCM resistance functions: the size ratio must be positive and finite");
  const double ratio = lambda >= 1.0 ? lambda : 1.0 / lambda;
  if (const FcmResistanceTable *fitted = find_generated(ratio))
    return fitted->pair_functions(lambda);
  try {
    FcmPairFunctions out = file_.pair_functions(lambda);
    if (!find(ratio)) ratios_.push_back({ratio, false, 0.0, std::string(), 0.0});
    return out;
  } catch (const std::out_of_range &) {
    check_complete_or_absent(lambda);
  }
  // eq. 45 fitted to the FCM pair resistance at this ratio, as tools/fcm_resistance_table does
  const auto start = std::chrono::steady_clock::now();
  FcmResistanceFit fit = fit_fcm_resistance(ratio);
  const FitWorst worst = worst_residual(fit);
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
  const FcmResistanceTable &fitted =
      generated_.emplace(ratio, FcmResistanceTable(std::move(fit.functions))).first->second;
  ratios_.push_back({ratio, true, worst.residual, worst.name, took.count()});
  return fitted.pair_functions(lambda);
}

std::vector<FcmResistanceLibrary::Ratio> FcmResistanceLibrary::take_new()
{
  std::vector<Ratio> out(ratios_.begin() + taken_, ratios_.end());
  taken_ = ratios_.size();
  return out;
}

std::string FcmResistanceLibrary::describe(const std::vector<Ratio> &ratios) const
{
  auto number = [](const char *format, double v) {
    char text[32];
    std::snprintf(text, sizeof text, format, v);
    return std::string(text);
  };
  std::string file, fitted;
  std::vector<const Ratio *> generated;
  for (const Ratio &r : ratios) {
    if (r.generated)
      generated.push_back(&r);
    else
      file += (file.empty() ? "" : ", ") + number("%.10g", r.lambda);
  }
  double seconds = 0.0;
  const Ratio *worst = nullptr;
  for (const Ratio *r : generated) {
    seconds += r->seconds;
    if (!worst || r->residual > worst->residual) worst = r;
    if (generated.size() <= 8)
      fitted += (fitted.empty() ? "" : ", ") + number("%.10g", r->lambda) + " (" +
          number("%.2e", r->residual) + " " + r->worst + ")";
  }
  if (generated.size() > 8) {
    const auto [low, high] =
        std::minmax_element(generated.begin(), generated.end(), [](const Ratio *a, const Ratio *b) {
          return a->lambda < b->lambda;
        });
    fitted = std::to_string(generated.size()) + " ratios from " + number("%.10g", (*low)->lambda) +
        " to " + number("%.10g", (*high)->lambda) + ", largest residual " +
        number("%.2e", worst->residual) + " (" + worst->worst + " at " +
        number("%.10g", worst->lambda) + ")";
  }
  std::string out;
  if (!file.empty()) out = "from " + source_ + ": " + file;
  if (!generated.empty())
    out += (out.empty() ? "" : "; ") + std::string("generated (fit residual max |fit - FCM|, ") +
        "acceptance " + number("%.0e", ACCEPTED_FIT_RESIDUAL) + "): " + fitted + " in " +
        number("%.3g", seconds) + " s";
  return out;
}

}    // namespace fcm
