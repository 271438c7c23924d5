/* This rank's slab of z-planes of the force / velocity grid (FFTW's padded r2c layout, three
   interleaved components; envelope_spreader.h gives the indexing). SpectralStokes owns the memory,
   EnvelopeSpreader writes and reads it. */

#ifndef FCM_GRID_SLAB_H
#define FCM_GRID_SLAB_H

namespace fcm {

struct GridSlab {
  int nx = 0, ny = 0, nz = 0;
  int nx_padded = 0;
  int z_begin = 0, z_count = 0;    // this rank's planes
  double *data = nullptr;
};

}    // namespace fcm

#endif
