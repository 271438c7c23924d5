/* The vocabulary of the two-sphere resistance functions (Jeffrey & Onishi 1984, Kim & Karrila 1991
   section 11.3), in one place: the 11 scalars of one block, the four blocks of a pair, their names and
   J&O's parity rule. Each scalar multiplies one tensor form of resistance_exact.h and pair_tensors.h:
   XA, YA of A; YB of B; XC, YC of C; XG, YG of G; YH of H; XM, YM, ZM of M.

   Parity rule: X_{3-a,3-b}(lambda) = (-1)^p X_ab(1/lambda), p = 1 for B and G (odd in d), 0 otherwise:
   the 21 and 22 scalars are the 12 and 11 scalars of the pair seen from sphere 2. */

#ifndef FCM_RESISTANCE_SCALARS_H
#define FCM_RESISTANCE_SCALARS_H

#include <array>
#include <string_view>

namespace fcm {

// The scalars of one block (alpha, beta) of the two-sphere resistance matrix.
struct ResistanceScalars {
  double XA, YA, YB, XC, YC, XG, YG, YH, XM, YM, ZM;
};

// All four blocks: s11, s12 normalised with a1; s21, s22 with a2 (resistance_exact.h).
struct PairResistance {
  ResistanceScalars s11, s12, s21, s22;
};

struct ResistanceField {
  const char *name;    // "XA" ... "ZM"
  double ResistanceScalars::*member;
  double parity;    // (-1)^p of the parity rule
};

// In the order of ResistanceScalars (and of the exact tables' columns).
inline constexpr std::array<ResistanceField, 11> kResistanceFields = {{
    {"XA", &ResistanceScalars::XA, 1.0},
    {"YA", &ResistanceScalars::YA, 1.0},
    {"YB", &ResistanceScalars::YB, -1.0},
    {"XC", &ResistanceScalars::XC, 1.0},
    {"YC", &ResistanceScalars::YC, 1.0},
    {"XG", &ResistanceScalars::XG, -1.0},
    {"YG", &ResistanceScalars::YG, -1.0},
    {"YH", &ResistanceScalars::YH, 1.0},
    {"XM", &ResistanceScalars::XM, 1.0},
    {"YM", &ResistanceScalars::YM, 1.0},
    {"ZM", &ResistanceScalars::ZM, 1.0},
}};

// The index in kResistanceFields of the scalar named `name` ("XA" ... "ZM"), or -1.
constexpr int resistance_field_index(std::string_view name)
{
  for (int f = 0; f < 11; f++)
    if (name == kResistanceFields[f].name) return f;
  return -1;
}

struct ResistanceBlock {
  const char *name;    // "11" ... "22"
  ResistanceScalars PairResistance::*member;
};

inline constexpr std::array<ResistanceBlock, 4> kResistanceBlocks = {{
    {"11", &PairResistance::s11},
    {"12", &PairResistance::s12},
    {"21", &PairResistance::s21},
    {"22", &PairResistance::s22},
}};

// Scalar `field` (index into kResistanceFields) of block `block` (index into kResistanceBlocks); the
// 44 scalars of a pair are numbered 11 block + field.
inline double &resistance_scalar(PairResistance &p, int block, int field)
{
  return p.*kResistanceBlocks[block].member.*kResistanceFields[field].member;
}
inline double resistance_scalar(const PairResistance &p, int block, int field)
{
  return p.*kResistanceBlocks[block].member.*kResistanceFields[field].member;
}

// The scalars of the pair seen from the other sphere: the 21 block is with_parity(12 block at
// 1/lambda), the 22 block with_parity(11 block at 1/lambda).
inline ResistanceScalars with_parity(ResistanceScalars s)
{
  for (const ResistanceField &f : kResistanceFields) s.*f.member *= f.parity;
  return s;
}

// a - b scalar by scalar: the tensor forms are linear in the scalars, so R_exact - R_FCM (eq. 44) is
// assembled once, from the difference.
inline PairResistance difference(PairResistance a, const PairResistance &b)
{
  for (int block = 0; block < 4; block++)
    for (int field = 0; field < 11; field++)
      resistance_scalar(a, block, field) -= resistance_scalar(b, block, field);
  return a;
}

}    // namespace fcm

#endif
