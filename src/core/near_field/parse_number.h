/* One syntax for numbers read from text (table files, command lines): the whole token is a finite
   double, or the reader is told where it is not. */

#ifndef FCM_PARSE_NUMBER_H
#define FCM_PARSE_NUMBER_H

#include <cmath>
#include <stdexcept>
#include <string>

namespace fcm {

// Throws std::runtime_error "where: 'token' is not a number" unless token is one finite number.
inline double parse_number(const std::string &token, const std::string &where)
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

}    // namespace fcm

#endif
