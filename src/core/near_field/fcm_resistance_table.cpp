#include "fcm_resistance_table.h"

#include "parse_number.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace fcm {

namespace {

  // table value * factor = Kim & Karrila's scalar: 6 pi mu a^2 (the paper's unit of B and G) over
  // 4 pi mu a^2 (Kim & Karrila's)
  constexpr double kPaperToKimKarrilaBG = 1.5;

  // The table's functions in the paper's order of Tables 1 and 3, and their factors.
  struct TableFunction {
    int field;    // index into kResistanceFields
    double factor;
  };
  constexpr std::array<TableFunction, 11> kPaperOrder = {{
      {resistance_field_index("XA"), 1.0},
      {resistance_field_index("XC"), 1.0},
      {resistance_field_index("XG"), kPaperToKimKarrilaBG},
      {resistance_field_index("YA"), 1.0},
      {resistance_field_index("YB"), kPaperToKimKarrilaBG},
      {resistance_field_index("YC"), 1.0},
      {resistance_field_index("YG"), kPaperToKimKarrilaBG},
      {resistance_field_index("YH"), 1.0},
      {resistance_field_index("XM"), -1.0},
      {resistance_field_index("YM"), -1.0},
      {resistance_field_index("ZM"), -1.0},
  }};
  // the factors by field
  constexpr std::array<double, 11> kFactor = [] {
    std::array<double, 11> out{};
    for (const TableFunction &t : kPaperOrder) out[t.field] = t.factor;
    return out;
  }();

  // X11A: the field's X/Y/Z, the block, the field's letter
  std::string name_of(int field, int block)
  {
    const char *f = kResistanceFields[field].name;
    return f[0] + std::string(kResistanceBlocks[block].name) + f[1];
  }

  struct Decoded {
    int field, block;
  };

  // the field and the block of a name, or throws std::invalid_argument
  Decoded decode(const std::string &name)
  {
    if (name.size() == 4)
      for (int b = 0; b < 4; b++)
        if (name.compare(1, 2, kResistanceBlocks[b].name) == 0) {
          const int f = resistance_field_index(std::string{name[0], name[3]});
          if (f >= 0) return {f, b};
        }
    throw std::invalid_argument("FCM resistance table: unknown function name '" + name + "'");
  }

}    // namespace

bool same_size_ratio(double a, double b)
{
  return std::fabs(a - b) <= 1e-5 * std::max(std::fabs(a), std::fabs(b));
}

std::vector<std::string> fcm_resistance_names(const std::string &block_a,
                                              const std::string &block_b)
{
  std::vector<std::string> out;
  for (const TableFunction &t : kPaperOrder)
    for (const std::string &b : {block_a, block_b}) {
      const char *f = kResistanceFields[t.field].name;
      out.push_back(f[0] + b + f[1]);
    }
  for (const auto &n : out) decode(n);    // validates the blocks
  return out;
}

double kim_karrila_factor(const std::string &name)
{
  return kFactor[decode(name).field];
}

double kim_karrila_scalar(const PairResistance &p, const std::string &name)
{
  const Decoded d = decode(name);
  return resistance_scalar(p, d.block, d.field);
}

FcmResistanceTable::FcmResistanceTable(std::vector<ResistancePolynomial> functions) :
    functions_(std::move(functions))
{
  for (size_t i = 0; i < functions_.size(); i++) {
    decode(functions_[i].name);
    for (size_t j = 0; j < i; j++)
      if (functions_[j].name == functions_[i].name &&
          same_size_ratio(functions_[j].lambda, functions_[i].lambda))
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
      if (q.name == p.name && same_size_ratio(q.lambda, p.lambda))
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
    if (p.name == name && same_size_ratio(p.lambda, lambda)) return true;
  return false;
}

const ResistancePolynomial &FcmResistanceTable::function(const std::string &name,
                                                         double lambda) const
{
  for (const auto &p : functions_)
    if (p.name == name && same_size_ratio(p.lambda, lambda)) return p;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.10g", lambda);
  throw std::out_of_range("FCM resistance table: no function " + name + " at lambda " + buffer);
}

FcmPairFunctions FcmResistanceTable::pair_functions(double lambda) const
{
  FcmPairFunctions out;
  for (int b = 0; b < 4; b++)
    for (const TableFunction &t : kPaperOrder) {
      const int f = t.field, k = 11 * b + f;
      const std::string name = name_of(f, b);
      if (contains(name, lambda)) {
        out.functions_[k] = function(name, lambda);
        out.factor_[k] = t.factor;
        continue;
      }
      // the parity rule: the pair seen from the other sphere (a table for a2/a1 = 2 serves 0.5 too)
      const std::string mirror = name_of(f, 3 - b);
      if (!contains(mirror, 1.0 / lambda)) {
        char buffer[160];
        std::snprintf(buffer, sizeof buffer,
                      "FCM resistance table: no function %s at lambda %.10g nor %s at 1/lambda "
                      "%.10g",
                      name.c_str(), lambda, mirror.c_str(), 1.0 / lambda);
        throw std::out_of_range(buffer);
      }
      out.functions_[k] = function(mirror, 1.0 / lambda);
      out.factor_[k] = kResistanceFields[f].parity * t.factor;
    }
  return out;
}

PairResistance FcmPairFunctions::evaluate(double eps) const
{
  PairResistance out{};
  for (int b = 0; b < 4; b++)
    for (int f = 0; f < 11; f++) {
      const int k = 11 * b + f;
      resistance_scalar(out, b, f) = factor_[k] * functions_[k](eps);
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

}    // namespace fcm
