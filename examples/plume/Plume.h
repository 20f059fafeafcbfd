#pragma once
// A smoke plume over the clean booth's work point as a time series of sparse OpenVDB grids, for
// the pipeline example. A closed-form stand-in for a flow solver, shaped like a starting plume:
//
//  * Stem. Smoke rises from the work point on the table top along a centreline bent downstream
//    (+x) by the booth's cross draught and swaying a little in y. Its Gaussian cross-section
//    widens linearly with height (entrainment, 0.12 m per metre) and its peak density falls as
//    the area grows.
//  * Cap. The front rises and slows, H(t) = Hmax (1 - exp(-t / tau)); a flattened blob sits on
//    it (the starting thermal), wider than the stem below and denser than it.
//  * Turbulence. A few travelling sine waves, advected upwards with the smoke, modulate the
//    density by up to about +-40 %.
//
// Densities are relative (about 1 at the source). Only voxels above the threshold are active;
// nothing lies below the table top. The grid's transform puts voxel (i,j,k) at world
// (i,j,k) * voxelSize, booth coordinates in metres (z up).
#include <openvdb/openvdb.h>

#include "base/Vec3.h"
#include "booth/BoothLayout.h"

namespace voxsurf::plume {

struct PlumeParams {
  double voxelSize = 0.02;  ///< metres
  double threshold = 0.01;  ///< voxels with density <= threshold stay inactive
  double riseMax = 1.35;    ///< Hmax, metres above the source
  double riseTime = 3.0;    ///< tau, seconds
  double drift = 0.3;       ///< downstream (+x) offset of the centreline at 1 m above the source
  double radius0 = 0.03;    ///< stem radius (Gaussian sigma) at the source
  double spread = 0.06;     ///< d sigma / d height
};

/// The plume's shape at time t (seconds since the release, t > 0).
class PlumeState {
 public:
  PlumeState(double t, const PlumeParams& params, const booth::BoothLayout& layout);

  /// Relative smoke density at world point p (>= 0; 0 below the table top).
  double density(const Vec3& p) const;
  /// World box outside which density() is below the threshold.
  Box3 bounds() const;
  double frontHeight() const { return m_front; }  ///< H(t), metres above the source

 private:
  struct Slice {
    double cx = 0, cy = 0;  // stem centre
    double stemInvTwoSigma2 = 0, stemAmp = 0;
  };
  Slice slice(double z) const;
  double density(const Slice& s, const Vec3& p) const;

  double m_t;
  PlumeParams m_params;
  Vec3 m_source;
  double m_floor;  // table top z
  double m_front;
  Vec3 m_capCentre;
  double m_capSigmaH, m_capSigmaZ, m_capAmp;
  friend openvdb::FloatGrid::Ptr makePlumeGrid(const PlumeState&, const PlumeParams&);
};

/// The sparse grid "density" of `state`, voxel size params.voxelSize, with float metadata
/// "time" (seconds).
openvdb::FloatGrid::Ptr makePlumeGrid(const PlumeState& state, const PlumeParams& params);

}  // namespace voxsurf::plume
