#pragma once
// The trilinear blend of a cell's 8 corners at a point of a ray, in one arithmetic for every
// route that samples a piece of the Lattice scheme: the brick sampler (VolumeMarch.cpp,
// marchBrick), the cell-by-cell march (samplePiece) and its direct samples behind a clipped
// corner. Which route takes a piece depends on the voxel-polygon index (a brick with triangles
// is walked cell by cell), so sharing the arithmetic is what keeps the image the same to the
// bit with and without the index (test Invariants.EveryRouteSamplesAPieceAlike).
//
// Shaded samples blend value and gradient together in float, four lanes of one 16-byte record
// per corner: the corner data are floats, and the blend's rounding (a few 1e-8 relative) is far
// below any step's discretisation error; one aligned load per corner and one lane per quantity
// take a third of the instructions of double lanes over separate value and gradient arrays.
// Values alone are blended in double.
#include <algorithm>
#include <cstddef>

#include "field/Volume.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace voxsurf {

/// Four floats in one SSE register (GCC's vector extension; plain code on other targets).
typedef float ShadedLanes __attribute__((vector_size(16)));

/// The weight of coordinate p in a cell whose lower face is at `face` (invWidth = 1 / its
/// width), clamped to the cell: the one formula of every route.
[[gnu::always_inline]] inline double cellWeightAt(double p, double face, double invWidth) {
  return std::clamp((p - face) * invWidth, 0.0, 1.0);
}

/// The weight of a ray point along one axis in the cell [c[i], c[i + 1]] (invWidth[i] = 1 / its
/// width): the point o + d t, clamped to the cell.
[[gnu::always_inline]] inline double cellWeight(double o, double d, double t, const double* c,
                                                const double* invWidth, int i) {
  return cellWeightAt(o + d * t, c[i], invWidth[i]);
}

/// A point's weights (u, v, w) in its cell, each in [0, 1].
struct CellWeights {
  double w[3];
};

/// The sum over the 8 corners of corner(n) * weight, corner (i, j, k) at n = i + sy j + sz k,
/// with the point's weights (u, v, w): x, then y, then z. `T` is double or ShadedLanes.
template <typename T, typename Corner, typename W>
[[gnu::always_inline]] inline T blendCorners(const Corner& corner, std::ptrdiff_t sy, std::ptrdiff_t sz, W u,
                                             W v, W w) {
  const T c00 = corner(0) * (1 - u) + corner(1) * u;
  const T c10 = corner(sy) * (1 - u) + corner(sy + 1) * u;
  const T c01 = corner(sz) * (1 - u) + corner(sz + 1) * u;
  const T c11 = corner(sy + sz) * (1 - u) + corner(sy + sz + 1) * u;
  return (c00 * (1 - v) + c10 * v) * (1 - w) + (c01 * (1 - v) + c11 * v) * w;
}

/// Value and gradient (lanes gx, gy, gz, value) of the corners base[n], in float.
[[gnu::always_inline]] inline ShadedLanes blendShaded(const ShadedNode* base, std::ptrdiff_t sy,
                                                      std::ptrdiff_t sz, const CellWeights& cw) {
  const auto corner = [base](std::ptrdiff_t n) __attribute__((always_inline)) {
    ShadedLanes r;
    __builtin_memcpy(&r, base + n, sizeof r);
    return r;
  };
  const ShadedLanes zero{};
  return blendCorners<ShadedLanes>(corner, sy, sz, zero + float(cw.w[0]), zero + float(cw.w[1]),
                                   zero + float(cw.w[2]));
}

/// The value of the corners base[n], in double, rounded to float.
[[gnu::always_inline]] inline float blendValues(const float* base, std::ptrdiff_t sy, std::ptrdiff_t sz,
                                                const CellWeights& cw) {
#if defined(__SSE2__)
  // blendCorners<double>'s products and sums two lanes at a time: the same operations on the
  // same operands in the same order, so the same bits (no FMA on the baseline target), in
  // about half the instructions. Lanes (lo, hi): a corner pair (n, n + 1) times (1 - u, u),
  // summed across into an edge's value; two edges times (1 - v, v); the two faces times
  // (1 - w, w).
  const double u = cw.w[0], v = cw.w[1], w = cw.w[2];
  const __m128d U = _mm_set_pd(u, 1 - u), V = _mm_set_pd(v, 1 - v), W = _mm_set_pd(w, 1 - w);
  const auto pair = [ base, U ](std::ptrdiff_t n) __attribute__((always_inline)) {
    const __m128 f = _mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(base + n)));
    return _mm_mul_pd(_mm_cvtps_pd(f), U);
  };
  const __m128d e0 = pair(0), e1 = pair(sy), e2 = pair(sz), e3 = pair(sy + sz);
  const __m128d y0 =
      _mm_mul_pd(_mm_add_pd(_mm_unpacklo_pd(e0, e1), _mm_unpackhi_pd(e0, e1)), V);  // (c00, c10)
  const __m128d y1 =
      _mm_mul_pd(_mm_add_pd(_mm_unpacklo_pd(e2, e3), _mm_unpackhi_pd(e2, e3)), V);  // (c01, c11)
  const __m128d z = _mm_mul_pd(_mm_add_pd(_mm_unpacklo_pd(y0, y1), _mm_unpackhi_pd(y0, y1)), W);
  return float(_mm_cvtsd_f64(_mm_add_sd(z, _mm_unpackhi_pd(z, z))));
#else
  const auto corner = [base](std::ptrdiff_t n) __attribute__((always_inline)) { return double(base[n]); };
  return float(blendCorners<double>(corner, sy, sz, cw.w[0], cw.w[1], cw.w[2]));
#endif
}

}  // namespace voxsurf
