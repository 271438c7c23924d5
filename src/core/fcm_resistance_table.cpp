#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include "fcm_resistance_table.h"

#include "fcm_pair_mobility.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace fcm {

namespace {

  // (X/Y/Z, function letter) -> field of ResistanceScalars, in the paper's order of Tables 1 and 3
  struct Function {
    char xyz, letter;
    double ResistanceScalars::*field;
    double factor;    // table * factor = Kim & Karrila
  };
  constexpr double kSix = 1.5;    // 6 pi mu a^2 (the paper) over 4 pi mu a^2 (Kim & Karrila)
  const std::array<Function, 11> kFunctions = {{
      {'X', 'A', &ResistanceScalars::XA, 1.0},
      {'X', 'C', &ResistanceScalars::XC, 1.0},
      {'X', 'G', &ResistanceScalars::XG, kSix},
      {'Y', 'A', &ResistanceScalars::YA, 1.0},
      {'Y', 'B', &ResistanceScalars::YB, kSix},
      {'Y', 'C', &ResistanceScalars::YC, 1.0},
      {'Y', 'G', &ResistanceScalars::YG, kSix},
      {'Y', 'H', &ResistanceScalars::YH, 1.0},
      {'X', 'M', &ResistanceScalars::XM, -1.0},
      {'Y', 'M', &ResistanceScalars::YM, -1.0},
      {'Z', 'M', &ResistanceScalars::ZM, -1.0},
  }};
  const char *const kBlocks[4] = {"11", "12", "21", "22"};
  constexpr std::array<ResistanceScalars PairResistance::*, 4> kPairBlocks = {
      &PairResistance::s11, &PairResistance::s12, &PairResistance::s21, &PairResistance::s22};

  // index into kFunctions and the block (0-3) of a name, or throws std::invalid_argument
  std::pair<int, int> decode(const std::string &name)
  {
    if (name.size() == 4)
      for (int b = 0; b < 4; b++)
        if (name.compare(1, 2, kBlocks[b]) == 0)
          for (int f = 0; f < 11; f++)
            if (name[0] == kFunctions[f].xyz && name[3] == kFunctions[f].letter) return {f, b};
    throw std::invalid_argument("FCM resistance table: unknown function name '" + name + "'");
  }

  std::string name_of(int f, int block)
  {
    return std::string(1, kFunctions[f].xyz) + kBlocks[block] + kFunctions[f].letter;
  }

  // size ratios match to 1e-5 relative: tables written with 6 digits (0.333333) still serve radii 1 and
  // 3, and the functions change by about as little as the ratio over such a difference
  bool same_lambda(double a, double b)
  {
    return std::fabs(a - b) <= 1e-5 * std::max(std::fabs(a), std::fabs(b));
  }

  double parse_number(const std::string &token, const std::string &where)
  {
    size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(token, &used);
    } catch (const std::exception &) {
      used = 0;
    }
    if (used != token.size() || !std::isfinite(v))
      throw std::runtime_error(where + ": '" + token + "' is not a number");
    return v;
  }

}    // namespace

std::vector<std::string> fcm_resistance_names(const std::string &block_a,
                                              const std::string &block_b)
{
  std::vector<std::string> out;
  for (const auto &f : kFunctions)
    for (const std::string &b : {block_a, block_b})
      out.push_back(std::string(1, f.xyz) + b + f.letter);
  for (const auto &n : out) decode(n);    // validates the blocks
  return out;
}

double kim_karrila_factor(const std::string &name)
{
  return kFunctions[decode(name).first].factor;
}

FcmResistanceTable::FcmResistanceTable(std::vector<ResistancePolynomial> functions) :
    functions_(std::move(functions))
{
  for (size_t i = 0; i < functions_.size(); i++) {
    decode(functions_[i].name);
    for (size_t j = 0; j < i; j++)
      if (functions_[j].name == functions_[i].name &&
          same_lambda(functions_[j].lambda, functions_[i].lambda))
        throw std::invalid_argument("FCM resistance table: " + functions_[i].name + " given twice");
  }
}

FcmResistanceTable FcmResistanceTable::read(const std::string &path)
{
  std::ifstream in(path);
  if (!in) throw std::runtime_error("FCM resistance table: cannot open '" + path + "'");
  return parse(in, path);
}

FcmResistanceTable FcmResistanceTable::parse(std::istream &in, const std::string &source)
{
  std::vector<ResistancePolynomial> functions;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    number++;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream fields(line);
    std::vector<std::string> tokens;
    for (std::string t; fields >> t;) tokens.push_back(t);
    if (tokens.empty()) continue;
    const std::string where = source + ":" + std::to_string(number);
    if (tokens.size() != 7)
      throw std::runtime_error(where + ": expected 'NAME lambda C0 C1 C2 C3 C4', got " +
                               std::to_string(tokens.size()) + " fields");
    ResistancePolynomial p;
    p.name = tokens[0];
    try {
      decode(p.name);
    } catch (const std::invalid_argument &e) {
      throw std::runtime_error(where + ": " + e.what());
    }
    p.lambda = parse_number(tokens[1], where);
    if (!(p.lambda > 0.0)) throw std::runtime_error(where + ": lambda must be > 0");
    for (int k = 0; k < 5; k++) p.c[k] = parse_number(tokens[2 + k], where);
    for (const auto &q : functions)
      if (q.name == p.name && same_lambda(q.lambda, p.lambda))
        throw std::runtime_error(where + ": " + p.name + " at lambda " + tokens[1] +
                                 " given twice");
    functions.push_back(p);
  }
  if (in.bad()) throw std::runtime_error(source + ": read error");
  return FcmResistanceTable(std::move(functions));
}

bool FcmResistanceTable::contains(const std::string &name, double lambda) const
{
  for (const auto &p : functions_)
    if (p.name == name && same_lambda(p.lambda, lambda)) return true;
  return false;
}

const ResistancePolynomial &FcmResistanceTable::function(const std::string &name,
                                                         double lambda) const
{
  for (const auto &p : functions_)
    if (p.name == name && same_lambda(p.lambda, lambda)) return p;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.10g", lambda);
  throw std::out_of_range("FCM resistance table: no function " + name + " at lambda " + buffer);
}

FcmPairFunctions FcmResistanceTable::pair_functions(double lambda) const
{
  FcmPairFunctions out;
  for (int b = 0; b < 4; b++)
    for (int f = 0; f < 11; f++) {
      const std::string name = name_of(f, b);
      const int k = 11 * b + f;
      if (contains(name, lambda)) {
        out.functions_[k] = function(name, lambda);
        out.factor_[k] = kFunctions[f].factor;
        continue;
      }
      // X_{3-a,3-b}(lambda) = (-1)^p X_ab(1/lambda), p = 1 for B and G: the pair seen from the other
      // sphere (a table for a2/a1 = 2 serves a2/a1 = 0.5 too)
      const std::string mirror = name_of(f, 3 - b);
      if (!contains(mirror, 1.0 / lambda)) {
        char buffer[160];
        std::snprintf(buffer, sizeof buffer,
                      "FCM resistance table: no function %s at lambda %.10g nor %s at 1/lambda "
                      "%.10g; generate them with fcm_resistance_table %.10g",
                      name.c_str(), lambda, mirror.c_str(), 1.0 / lambda, lambda);
        throw std::out_of_range(buffer);
      }
      const char letter = kFunctions[f].letter;
      const double parity = (letter == 'B' || letter == 'G') ? -1.0 : 1.0;
      out.functions_[k] = function(mirror, 1.0 / lambda);
      out.factor_[k] = parity * kFunctions[f].factor;
    }
  return out;
}

PairResistance FcmPairFunctions::evaluate(double eps) const
{
  PairResistance out{};
  for (int b = 0; b < 4; b++)
    for (int f = 0; f < 11; f++) {
      const int k = 11 * b + f;
      out.*kPairBlocks[b].*kFunctions[f].field = factor_[k] * functions_[k](eps);
    }
  return out;
}

void FcmResistanceTable::write(std::ostream &out, int digits) const
{
  char buffer[256];
  for (const auto &p : functions_) {
    std::snprintf(buffer, sizeof buffer, "%-5s %-8.17g", p.name.c_str(), p.lambda);
    out << buffer;
    for (double c : p.c) {
      std::snprintf(buffer, sizeof buffer, " %*.*f", digits + 4, digits, c);
      out << buffer;
    }
    out << '\n';
  }
}

PairResistance fcm_pair_resistance(double lambda, double eps, double *residual)
{
  if (!(std::isfinite(lambda) && lambda > 0.0))
    throw std::invalid_argument("fcm_pair_resistance: lambda must be > 0");
  if (!(std::isfinite(eps) && eps > -2.0))
    throw std::invalid_argument("fcm_pair_resistance: eps must be > -2 (centres apart)");
  const double a1 = 1.0, a2 = lambda, mu = 1.0;
  const double x12[3] = {0.0, 0.0, (a1 + a2) * (1.0 + 0.5 * eps)};
  const PairMatrix m = fcm_pair_mobility(a1, a2, x12, mu);
  const PairMatrix r = m.partialPivLu().inverse();
  return project_resistance(r, a1, a2, x12, mu, residual);
}

FcmResistanceFit fit_fcm_resistance(double lambda, int samples, double eps_max)
{
  if (samples < 5) throw std::invalid_argument("fit_fcm_resistance: samples must be >= 5");
  if (!(std::isfinite(eps_max) && eps_max > 0.0))
    throw std::invalid_argument("fit_fcm_resistance: eps_max must be > 0");
  FcmResistanceFit fit;
  fit.lambda = lambda;
  const int blocks = lambda == 1.0 ? 2 : 4;
  // functions in the paper's order, block by block pairs: 11/12 first, then 21/22
  std::vector<std::pair<int, int>> order;    // (function, block)
  for (int pair = 0; pair < blocks / 2; pair++)
    for (int f = 0; f < 11; f++)
      for (int b = 2 * pair; b < 2 * pair + 2; b++) order.push_back({f, b});
  fit.values.assign(order.size(), std::vector<double>(samples));
  for (int k = 0; k < samples; k++) {
    const double eps = eps_max * (k + 1) / samples;
    fit.eps.push_back(eps);
    double residual = 0.0;
    const PairResistance p = fcm_pair_resistance(lambda, eps, &residual);
    fit.max_projection_residual = std::max(fit.max_projection_residual, residual);
    for (size_t i = 0; i < order.size(); i++) {
      const auto &fn = kFunctions[order[i].first];
      fit.values[i][k] = (p.*kPairBlocks[order[i].second].*fn.field) / fn.factor;
    }
  }
  // least squares for eq. 45, on the Vandermonde matrix in eps / eps_max (better conditioned)
  Eigen::MatrixXd v(samples, 5);
  for (int k = 0; k < samples; k++) {
    const double t = fit.eps[k] / eps_max;
    double power = 1.0;
    for (int j = 0; j < 5; j++, power *= t) v(k, j) = power;
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(v);
  for (size_t i = 0; i < order.size(); i++) {
    Eigen::VectorXd y(samples);
    for (int k = 0; k < samples; k++) y(k) = fit.values[i][k];
    const Eigen::VectorXd c = qr.solve(y);
    ResistancePolynomial p;
    p.name = name_of(order[i].first, order[i].second);
    p.lambda = lambda;
    double scale = 1.0;
    for (int j = 0; j < 5; j++, scale /= eps_max) p.c[j] = c(j) * scale;
    double worst = 0.0;
    for (int k = 0; k < samples; k++) worst = std::max(worst, std::fabs(p(fit.eps[k]) - y(k)));
    fit.functions.push_back(p);
    fit.max_residual.push_back(worst);
  }
  return fit;
}

}    // namespace fcm
