/* The Kronecker delta and the Levi-Civita symbol, for index loops over {0, 1, 2} that write tensor
   forms as they are printed (Kim & Karrila 11.3, Yeo & Maxey eq. 10). */

#ifndef FCM_TENSOR_SYMBOLS_H
#define FCM_TENSOR_SYMBOLS_H

namespace fcm {

inline double delta(int i, int j)
{
  return i == j ? 1.0 : 0.0;
}

// +1, -1 or 0
inline double levi(int i, int j, int k)
{
  return 0.5 * (i - j) * (j - k) * (k - i);
}

}    // namespace fcm

#endif
