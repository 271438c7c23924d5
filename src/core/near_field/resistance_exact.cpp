#include "resistance_exact.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>

/* Which form where, measured against ../shared/reference/two_sphere_exact/
   scalars_general_resistance.txt (its rows with s' >= 2.025 are Wilson's Lamb-method values; those
   with s' <= 2.02 are Townsend's near-field forms). Error = |ours - table| / max(|table|,
   0.01 max|table|), the largest over the 11 and 12 scalars, for lambda = 0.1 / 1 / 10:

     xi               [.025, .05)              [.05, .2)                [.2, .8)
     series (here)    1.1e-2 / 4.1e-3 / 1.1e-2  3.7e-4 / 2.2e-4 / 3.7e-4  5.6e-5 / 1.4e-4 / 1.6e-4
       without ZM     5.3e-4 / 1.1e-4 / 5.5e-4  1.2e-4 / 3.7e-6 / 2.1e-4  5.6e-5 / 3.0e-6 / 1.6e-4
     paper, 4.1       3.9e-1 / 1.6e-1 / 9.5e-1  6.5e-1 / 7.8e-2 / 6.5e-1  1.6e+1 / 2.8e+0 / 1.6e+1

   ("paper": near-field forms for xi < 0.05, and beyond that J&O's series to the same order 200
   for YA YB YC YG YH, the near-field forms for the rest. For 0.8 <= xi <= 2.5 the series errs by
   at most 2.1e-6.) The near-field forms leave out an O(xi) term, about 0.5 max(lambda, 1/lambda) xi
   relative to the series, so the series is better wherever the table is exact. The truncation of
   the series at order 200, estimated against order 260, is at most 2e-4 (xi = 0.025), 1.4e-5
   (0.05) and 1.2e-7 (0.1) relative to max(|value|, 0.1); beyond that the differences above are the
   table's own: they do not change between series orders 100, 150 and 200 where those have
   converged (xi >= 0.2), and they grow smoothly towards contact, as those of a truncated multipole
   (Lamb) solution do; ZM has the largest. Below xi = 0.025 there is no exact data. There the
   truncation reaches 8e-4 of max(|value|, 0.1); the contact constants move by at most 1.3e-4
   (lambda = 1), 3e-5 (0.1) and 5.7e-3 (10, in X12M, a constant of 2.33) from order 200 to 260.
   The near-field forms, kept for xi < near_field_limit(), agree with the series there to 1e-6. */

namespace fcm {
namespace {

  // Highest power of 1/s' kept in the J&O series. The residual coefficients (series less the
  // closed-form singular part) decay like m^-3, from the xi^2 ln xi term of the near field, but
  // carry a slowly decaying oscillation that limits the contact constants (see the measurements
  // above).
  constexpr int kOrder = 200;

  // Pascal's triangle up to row 2 kOrder + 2, the largest n + s the recurrences meet.
  class Binomials {
   public:
    Binomials() : rows_(2 * kOrder + 3), c_(static_cast<std::size_t>(rows_) * rows_, 0.0)
    {
      for (int n = 0; n < rows_; ++n) {
        at(n, 0) = 1.0;
        for (int k = 1; k <= n; ++k) at(n, k) = at(n - 1, k - 1) + (k < n ? at(n - 1, k) : 0.0);
      }
    }
    double operator()(int n, int k) const { return c_[static_cast<std::size_t>(n) * rows_ + k]; }

   private:
    double &at(int n, int k) { return c_[static_cast<std::size_t>(n) * rows_ + k]; }
    int rows_;
    std::vector<double> c_;
  };

  // The coefficients P_npq, V_npq, Q_npq of one J&O recurrence for p + q <= kOrder. Every
  // recurrence lowers p + q, the coefficients vanish for n > p + 1 (bar the initial ones, n <= 2),
  // and the 1/s' expansion to kOrder needs only n <= kOrder - (p + q) + 1: that is all that is
  // stored. For the same reason the sums over s below stop at q/2 + 1: every later term reads a
  // vanishing coefficient.
  class Recurrence {
   public:
    Recurrence() : start_((kOrder + 1) * (kOrder + 1)), count_((kOrder + 1) * (kOrder + 1), 0)
    {
      std::size_t size = 0;
      for (int p = 0; p <= kOrder; ++p)
        for (int q = 0; p + q <= kOrder; ++q) {
          const int slot = p * (kOrder + 1) + q;
          start_[slot] = size;
          count_[slot] = std::max(2, std::min(p + 1, kOrder - (p + q) + 1));
          size += count_[slot];
        }
      p_.assign(size, 0.0);
      v_.assign(size, 0.0);
      q_.assign(size, 0.0);
    }

    double P(int n, int p, int q) const { return get(p_, n, p, q); }
    double V(int n, int p, int q) const { return get(v_, n, p, q); }
    double Q(int n, int p, int q) const { return get(q_, n, p, q); }

    // Calls step(n, p, q) for every stored coefficient, in increasing p + q, and stores what it
    // returns.
    template <class Step> void fill(Step step)
    {
      for (int k = 0; k <= kOrder; ++k)
        for (int q = 0; q <= k; ++q) {
          const int p = k - q, slot = p * (kOrder + 1) + q;
          for (int n = 1; n <= count_[slot]; ++n) {
            const std::size_t i = start_[slot] + n - 1;
            const auto pvq = step(n, p, q);
            p_[i] = pvq.p;
            v_[i] = pvq.v;
            q_[i] = pvq.q;
          }
        }
    }

   private:
    double get(const std::vector<double> &a, int n, int p, int q) const
    {
      if (n < 1 || p < 0 || q < 0) return 0.0;
      const int slot = p * (kOrder + 1) + q;
      return n > count_[slot] ? 0.0 : a[start_[slot] + n - 1];
    }

    std::vector<std::size_t> start_;
    std::vector<int> count_;
    std::vector<double> p_, v_, q_;
  };

  struct PVQ {
    double p, v, q;
  };

  // The recurrences are those of J&O, Jeffrey 1992 and Ichiki 2013 as corrected by Townsend
  // (arXiv:1802.08226; the listing the reference points to, source T), equation numbers as cited
  // there. Axisymmetric problems (XA, XG, XM): Townsend (5)-(8); the initial coefficient n0 = 1 is
  // the translating sphere, n0 = 2 the sphere in strain (Ichiki (104)).
  Recurrence axisymmetric(const Binomials &binom, int n0)
  {
    Recurrence r;
    r.fill([&](int n, int p, int q) {
      if (p == 0 && q == 0) return PVQ{double(n == n0), double(n == n0), 0.0};
      const double N = n;
      double sp = 0.0, sv = 0.0;
      for (int s = 1; s <= std::min(q, q / 2 + 1); ++s) {
        const double S = s, b = binom(n + s, n);
        sp += b *
            (N * (2 * N + 1) * (2 * N * S - N - S + 2) / (2 * (N + 1) * (2 * S - 1) * (N + S)) *
                 r.P(s, q - s, p - n + 1) -
             N * (2 * N - 1) / (2 * (N + 1)) * r.P(s, q - s, p - n - 1) -
             N * (4 * N * N - 1) / (2 * (N + 1) * (2 * S + 1)) * r.V(s, q - s - 2, p - n + 1));
        sv += b * r.P(s, q - s, p - n - 1);
      }
      return PVQ{sp, sp - 2 * N / ((N + 1) * (2 * N + 3)) * sv, 0.0};
    });
    return r;
  }

  // Transverse problems: J&O (4.6)-(4.11) and Townsend (18) (YA, YB, YG: P_100 = 1), J&O
  // (7.3)-(7.5) (YC, YH: Q_100 = 1), Jeffrey 1992 (58) (YM: P_200 = 1).
  Recurrence transverse(const Binomials &binom, int np, int nq)
  {
    Recurrence r;
    r.fill([&](int n, int p, int q) {
      if (p == 0 && q == 0) return PVQ{double(n == np), double(n == np), double(n == nq)};
      const double N = n;
      double sp = 0.0, sv = 0.0, sq = 0.0;
      for (int s = 1; s <= std::min(q, q / 2 + 1); ++s) {
        const double S = s, b = binom(n + s, n + 1);
        sp += b *
            ((2 * N + 1) / (2 * (N + 1)) * (3 * (N + S) - (N * S + 1) * (2 * N * S - S - N + 2)) /
                 (S * (N + S) * (2 * S - 1)) * r.P(s, q - s, p - n + 1) +
             N * (2 * N - 1) / (2 * (N + 1)) * r.P(s, q - s, p - n - 1) +
             N * (4 * N * N - 1) / (2 * (N + 1) * (2 * S + 1)) * r.V(s, q - s - 2, p - n + 1) -
             2 * (4 * N * N - 1) / (3 * (N + 1)) * r.Q(s, q - s - 1, p - n + 1));
        sq += b *
            (S / (N + 1) * r.Q(s, q - s - 1, p - n) -
             3 / (2 * N * S * (N + 1)) * r.P(s, q - s, p - n));
        sv += b * r.P(s, q - s, p - n - 1);
      }
      return PVQ{sp, sp + 2 * N / ((N + 1) * (2 * N + 3)) * sv, sq};
    });
    return r;
  }

  // The d^(2) strain mode (ZM): Jeffrey 1992 (73)-(76), P_200 = 1.
  Recurrence strain_mode2(const Binomials &binom)
  {
    Recurrence r;
    r.fill([&](int n, int p, int q) {
      if (p == 0 && q == 0) return PVQ{double(n == 2), double(n == 2), 0.0};
      const double N = n;
      double sp = 0.0, sv = 0.0, sq = 0.0;
      for (int s = 2; s <= std::min(q, q / 2 + 1); ++s) {
        const double S = s, b = binom(n + s, n + 2);
        sp += b *
            (-2 * (2 * N + 1) * (2 * N - 1) / (N + 1) * r.Q(s, q - s - 1, p - n + 1) +
             N * (2 * N + 1) * (2 * N - 1) / (2 * (N + 1) * (2 * S + 1)) *
                 r.V(s, q - s - 2, p - n + 1) +
             (2 * N + 1) / (N + 1) *
                 (N * S * (N + S - 2 * N * S - 2) - 4 * (2 * N * S - 4 * S - 4 * N + 2)) /
                 (2 * S * (N + S) * (2 * S - 1)) * r.P(s, q - s, p - n + 1) +
             N * (2 * N - 1) / (2 * (N + 1)) * r.P(s, q - s, p - n - 1));
        sq += b *
            (S / (N + 1) * r.Q(s, q - s - 1, p - n) - 2 / (N * S * (N + 1)) * r.P(s, q - s, p - n));
        sv += b * r.P(s, q - s, p - n - 1);
      }
      return PVQ{sp, sp + 2 * N / ((N + 1) * (2 * N + 3)) * sv, sq};
    });
    return r;
  }

  // Rotation about the line of centres (XC, J&O section 6): only Q coefficients, Q_100 = 1, with
  // Q_npq = sum_s C(n+s, n+1) Q_s(q-s-1)(p-n). Not in the reference (which gives XC near contact in
  // closed form); checked instead: its f_k equal Ichiki's tabulated ones (kichiki/libstokes XC.c,
  // to k = 35), and its contact values lambda^3/(1+lambda)^3 zeta(3, lambda/(1+lambda)) and
  // -lambda^3/(1+lambda)^3 zeta(3), those of reference 1.1 (tested).
  Recurrence torsion(const Binomials &binom)
  {
    Recurrence r;
    r.fill([&](int n, int p, int q) {
      if (p == 0 && q == 0) return PVQ{0.0, 0.0, double(n == 1)};
      double sq = 0.0;
      for (int s = 1; s <= std::min(q, q / 2 + 1); ++s)
        sq += binom(n + s, n + 1) * r.Q(s, q - s - 1, p - n);
      return PVQ{0.0, 0.0, sq};
    });
    return r;
  }

  // f_m 2^-m of one function as a polynomial in lambda: coef[m (m + 1) / 2 + q] multiplies
  // lambda^q, times one more lambda for odd m where odd_lambda (the lambda^(q + m mod 2) of the
  // C, H and M problems).
  struct Series {
    std::vector<double> coef;
    bool odd_lambda;
  };

  enum class Moment { P, Q };

  Series extract(const Recurrence &r, Moment which, int n, double factor, bool odd_lambda)
  {
    Series out{std::vector<double>(), odd_lambda};
    out.coef.reserve((kOrder + 1) * (kOrder + 2) / 2);
    for (int m = 0; m <= kOrder; ++m)
      for (int q = 0; q <= m; ++q)
        out.coef.push_back(factor * (which == Moment::P ? r.P(n, m - q, q) : r.Q(n, m - q, q)));
    return out;
  }

  // The lambda-independent series of the 11 functions, in the order of ResistanceScalars, computed
  // once per process (0.7 s). The n = 2 coefficients of the force and torque problems give G and H,
  // with the factors 3/4 (XG, YG: Ichiki (94), (115)) and -3/8 (YH: Ichiki (120)); YB takes 2 Q
  // (Townsend (21)).
  const std::array<Series, 11> &series_tables()
  {
    static const std::array<Series, 11> tables = [] {
      const Binomials binom;
      std::array<Series, 11> t;
      {
        const Recurrence r = axisymmetric(binom, 1);
        t[0] = extract(r, Moment::P, 1, 1.0, false);     // XA
        t[5] = extract(r, Moment::P, 2, 0.75, false);    // XG
      }
      t[8] = extract(axisymmetric(binom, 2), Moment::P, 2, 1.0, true);    // XM
      {
        const Recurrence r = transverse(binom, 1, 0);
        t[1] = extract(r, Moment::P, 1, 1.0, false);     // YA
        t[2] = extract(r, Moment::Q, 1, 2.0, false);     // YB
        t[6] = extract(r, Moment::P, 2, 0.75, false);    // YG
      }
      {
        const Recurrence r = transverse(binom, 0, 1);
        t[4] = extract(r, Moment::Q, 1, 1.0, true);       // YC
        t[7] = extract(r, Moment::P, 2, -0.375, true);    // YH
      }
      t[9] = extract(transverse(binom, 2, 0), Moment::P, 2, 1.0, true);    // YM
      t[10] = extract(strain_mode2(binom), Moment::P, 2, 1.0, true);       // ZM
      t[3] = extract(torsion(binom), Moment::Q, 1, 1.0, true);             // XC
      return t;
    }();
    return tables;
  }

  // Near-contact singular coefficients of 1/xi, ln(1/xi), xi ln(1/xi), in K&K normalisation,
  // relative to the sign of the series (reference 1.1: J&O, Jeffrey 1992 and Townsend 2023 as cited
  // there).
  struct Singular {
    double h1, h2, h3;
  };

  // parity11: the 11 series has even (0) or odd (1) powers of 1/s', the 12 series the others.
  // sign12: the K&K 12 scalar is sign12 times its series (reference 2.1, converted as in 1.0).
  struct Kind {
    int parity11;
    double sign12;
    Singular (*h11)(double);
    Singular (*h12)(double);
  };

  double cube(double x)
  {
    return x * x * x;
  }

  Singular xa(double l)
  {
    const double c = cube(1 + l);
    return {2 * l * l / c, l * (1 + 7 * l + l * l) / (5 * c),
            (1 + 18 * l - 29 * l * l + 18 * cube(l) + l * cube(l)) / (42 * c)};
  }
  Singular ya(double l)
  {
    const double c = cube(1 + l);
    return {0.0, 4 * l * (2 + l + 2 * l * l) / (15 * c),
            2 * (16 - 45 * l + 58 * l * l - 45 * cube(l) + 16 * l * cube(l)) / (375 * c)};
  }
  Singular yb(double l)
  {
    const double c = (1 + l) * (1 + l);
    return {0.0, -l * (4 + l) / (5 * c), -(32 - 33 * l + 83 * l * l + 43 * cube(l)) / (250 * c)};
  }
  Singular xc(double l)
  {
    return {0.0, 0.0, -l * l / (4 * (1 + l))};
  }
  Singular yc11(double l)
  {
    return {0.0, 2 * l / (5 * (1 + l)), (8 + 6 * l + 33 * l * l) / (125 * (1 + l))};
  }
  Singular yc12(double l)
  {
    return {0.0, l * l / (10 * (1 + l)), l * (43 - 24 * l + 43 * l * l) / (500 * (1 + l))};
  }
  Singular xg(double l)
  {
    const double c = cube(1 + l);
    return {3 * l * l / c, 3 * (l + 12 * l * l - 4 * cube(l)) / (10 * c),
            (5 + 181 * l - 453 * l * l + 566 * cube(l) - 65 * l * cube(l)) / (140 * c)};
  }
  Singular yg(double l)
  {
    const double c = cube(1 + l);
    return {0.0, (4 * l - l * l + 7 * cube(l)) / (10 * c),
            (32 - 179 * l + 532 * l * l - 356 * cube(l) + 221 * l * cube(l)) / (500 * c)};
  }
  Singular yh11(double l)
  {
    const double c = (1 + l) * (1 + l);
    return {0.0, (2 * l - l * l) / (10 * c), (16 - 61 * l + 180 * l * l + 2 * cube(l)) / (500 * c)};
  }
  Singular yh12(double l)
  {
    const double c = (1 + l) * (1 + l);
    return {0.0, (l * l + 7 * cube(l)) / (20 * c),
            (43 * l + 147 * l * l - 185 * cube(l) + 221 * l * cube(l)) / (1000 * c)};
  }
  Singular xm11(double l)
  {
    const double c = cube(1 + l);
    return {6 * l * l / (5 * c), 3 * (l + 17 * l * l - 9 * cube(l)) / (25 * c),
            (5 + 272 * l - 831 * l * l + 1322 * cube(l) - 415 * l * cube(l)) / (350 * c)};
  }
  Singular xm12(double l)
  {
    const double c = cube(1 + l);
    return {6 * cube(l) / (5 * c), 3 * (-4 * l * l + 17 * cube(l) - 4 * l * cube(l)) / (25 * c),
            (-65 * l + 832 * l * l - 1041 * cube(l) + 832 * l * cube(l) - 65 * l * l * cube(l)) /
                (350 * c)};
  }
  Singular ym11(double l)
  {
    const double c = cube(1 + l);
    return {0.0, 6 * (l - l * l + 4 * cube(l)) / (25 * c),
            (24 - 201 * l + 882 * l * l - 1182 * cube(l) + 591 * l * cube(l)) / (625 * c)};
  }
  Singular ym12(double l)
  {
    const double c = cube(1 + l);
    return {0.0, 3 * (7 * l * l - 10 * cube(l) + 7 * l * cube(l)) / (50 * c),
            3 * l * (221 - 728 * l + 1902 * l * l - 728 * cube(l) + 221 * l * cube(l)) /
                (2500 * c)};
  }
  Singular zm(double l)
  {
    return {0.0, 0.0, -3 * (l * l + l * cube(l)) / (10 * cube(1 + l))};
  }

  // In the order of kResistanceFields.
  constexpr std::array<Kind, 11> kKinds = {{
      {0, -1.0, xa, xa},
      {0, -1.0, ya, ya},
      {1, -1.0, yb, yb},
      {0, -1.0, xc, xc},
      {0, 1.0, yc11, yc12},
      {1, -1.0, xg, xg},
      {1, -1.0, yg, yg},
      {0, 1.0, yh11, yh12},
      {0, 1.0, xm11, xm12},
      {0, 1.0, ym11, ym12},
      {0, -1.0, zm, zm},
  }};

  // Taylor coefficient of x^m in the closed-form singular part (reference 1.4): with x = 2/s' and
  // s1 = 1 - x^2, even: h1/s1 - h2 ln s1 - h3 s1 ln s1; odd: h1 x/s1 + h2 L + h3 (s1 L + 2x),
  // L = ln((1+x)/(1-x)). Both are h1 + 2 h2/m - 4 h3/(m (m-2)), except m = 0 (h1) and m = 2
  // (h1 + h2 + h3).
  double singular_coefficient(const Singular &h, int m)
  {
    if (m == 0) return h.h1;
    if (m == 2) return h.h1 + h.h2 + h.h3;
    return h.h1 + 2 * h.h2 / m - 4 * h.h3 / (double(m) * (m - 2));
  }

  std::string to_string(double v)
  {
    std::ostringstream out;
    out.precision(17);
    out << v;
    return out.str();
  }

}    // namespace

std::array<ExactResistance::Block, 2> ExactResistance::blocks_for(double lambda)
{
  const std::array<Series, 11> &tables = series_tables();
  // f_m t^-m with t = (1 + lambda) s' is c_m x^m, c_m = sum_q coef lambda^q (1+lambda)^-m; the
  // powers of w = lambda/(1+lambda) and u = 1/(1+lambda) keep every term in range.
  std::vector<double> wp(kOrder + 1, 1.0), up(kOrder + 1, 1.0);
  for (int k = 1; k <= kOrder; ++k) {
    wp[k] = wp[k - 1] * lambda / (1 + lambda);
    up[k] = up[k - 1] / (1 + lambda);
  }
  std::array<Block, 2> out;
  for (std::size_t i = 0; i < kKinds.size(); ++i) {
    const Kind &kind = kKinds[i];
    const Series &series = tables[i];
    std::vector<double> c(kOrder + 1);
    for (int m = 0; m <= kOrder; ++m) {
      const double *coef = series.coef.data() + m * (m + 1) / 2;
      double sum = 0.0;
      for (int q = 0; q <= m; ++q) sum += coef[q] * wp[q] * up[m - q];
      c[m] = (series.odd_lambda && m % 2 == 1) ? lambda * sum : sum;
    }
    for (int b = 0; b < 2; ++b) {
      Scalar &f = out[b][i];
      const Singular h = b == 0 ? kind.h11(lambda) : kind.h12(lambda);
      f.sign = b == 0 ? 1.0 : kind.sign12;
      f.parity = b == 0 ? kind.parity11 : 1 - kind.parity11;
      f.h1 = h.h1;
      f.h2 = h.h2;
      f.h3 = h.h3;
      f.residual.clear();
      double sum = 0.0, moment = 0.0;
      int last = f.parity, counted = 0;
      for (int m = f.parity; m <= kOrder; m += 2) {
        const double r = c[m] - singular_coefficient(h, m);
        f.residual.push_back(r);
        sum += r;
        last = m;
        if (2 * m > kOrder) {
          moment += double(m) * m * m * r;
          ++counted;
        }
      }
      // Residuals ~ A / m^3: A from the upper half of the orders, and the sum over the omitted
      // orders (step 2) as the integral 1 / (4 (last + 1)^2).
      f.tail = moment / counted / (4.0 * (last + 1.0) * (last + 1.0));
      // Contact value of the closed-form part less its singular terms: 3 h1 / 4 (even), h1 / 4 +
      // 2 h2 ln 2 + 2 h3 (odd); with the residual sum this is J&O's constant (e.g. (3.22), (3.23)).
      const double offset = f.parity == 0 ? 0.75 * h.h1
                                          : 0.25 * h.h1 + 2 * h.h2 * std::log(2.0) + 2 * h.h3;
      f.constant = offset + sum + f.tail;
    }
  }
  return out;
}

ExactResistance::ExactResistance(double lambda)
{
  if (!std::isfinite(lambda) || !(lambda >= 1.0 / kMaxSizeRatio) || !(lambda <= kMaxSizeRatio))
    throw std::invalid_argument("ExactResistance: size ratio lambda = a2/a1 = " +
                                to_string(lambda) + " must be finite and within [1/" +
                                to_string(kMaxSizeRatio) + ", " + to_string(kMaxSizeRatio) + "]");
  near_limit_ = 1e-6 * std::min(lambda, 1.0 / lambda);
  const std::array<Block, 2> direct = blocks_for(lambda), swapped = blocks_for(1.0 / lambda);
  blocks_[0] = direct[0];
  blocks_[1] = direct[1];
  blocks_[2] = swapped[1];
  blocks_[3] = swapped[0];
  for (int b = 2; b < 4; ++b)
    for (std::size_t i = 0; i < kKinds.size(); ++i)
      blocks_[b][i].sign *= kResistanceFields[i].parity;
  std::size_t rows = 0;
  for (const Block &block : blocks_)
    for (const Scalar &f : block) rows = std::max(rows, f.residual.size() + 1);
  series_.assign(rows, std::array<double, kLanes>{});
  for (int b = 0; b < 4; ++b)
    for (std::size_t i = 0; i < kKinds.size(); ++i) {
      const Scalar &f = blocks_[b][i];
      const std::size_t k = 11 * b + i;
      for (std::size_t m = 0; m < f.residual.size(); ++m) series_[m][k] = f.residual[m];
      series_[f.residual.size()][k] = f.tail;
    }
}

double ExactResistance::Scalar::near_field(double xi) const
{
  const double ln = -std::log(xi);
  return sign * (h1 / xi + h2 * ln + constant + h3 * xi * ln);
}

PairResistance ExactResistance::evaluate(double xi) const
{
  if (!std::isfinite(xi) || !(xi > 0.0))
    throw std::invalid_argument("ExactResistance: gap xi = 2h/(a1+a2) = " + to_string(xi) +
                                " must be finite and > 0");
  PairResistance out;
  if (xi < near_limit_) {
    for (int b = 0; b < 4; ++b)
      for (int i = 0; i < 11; ++i) resistance_scalar(out, b, i) = blocks_[b][i].near_field(xi);
    return out;
  }
  const double s = 2.0 + xi, x = 2.0 / s, x2 = x * x;
  const double s1 = (xi / s) * ((4.0 + xi) / s);    // 1 - x^2, free of cancellation and overflow
  const double ln_s1 = std::log(s1);
  const double big_l = std::log((4.0 + xi) / xi);    // ln((1+x)/(1-x))
  // the residual series of all 44 scalars, Horner in x^2 from the top order (tails included)
  std::array<double, kLanes> sum{};
  for (auto row = series_.rbegin(); row != series_.rend(); ++row)
    for (int k = 0; k < kLanes; ++k) sum[k] = sum[k] * x2 + (*row)[k];
  for (int b = 0; b < 4; ++b)
    for (int i = 0; i < 11; ++i) {
      const Scalar &f = blocks_[b][i];
      const double series = sum[11 * b + i];
      const double value = f.parity == 0
          ? f.h1 / s1 - f.h2 * ln_s1 - f.h3 * s1 * ln_s1 + series
          : f.h1 * x / s1 + f.h2 * big_l + f.h3 * (s1 * big_l + 2.0 * x) + x * series;
      resistance_scalar(out, b, i) = f.sign * value;
    }
  return out;
}

}    // namespace fcm
