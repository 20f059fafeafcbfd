#include "plume/Plume.h"

#include <algorithm>
#include <cmath>

namespace voxsurf::plume {

namespace {
constexpr double kSway = 0.03;         // m, sideways sway of the centreline
constexpr double kUpdraft = 0.35;      // m/s, speed the turbulence pattern is carried up with
constexpr double kSourceDepth = 0.01;  // m, the source sits this far above the table top

double smoothstep(double a, double b, double x) {
  const double u = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return u * u * (3 - 2 * u);
}
}  // namespace

PlumeState::PlumeState(double t, const PlumeParams& params, const booth::BoothLayout& layout)
    : m_t(t), m_params(params) {
  m_floor = layout.tableCentre.z;
  m_source = layout.workPoint + Vec3{0, 0, kSourceDepth};
  m_front = params.riseMax * (1 - std::exp(-t / params.riseTime));
  const Slice top = slice(m_source.z + m_front);
  const double sigmaFront = params.radius0 + params.spread * m_front;
  m_capCentre = {top.cx, top.cy, m_source.z + m_front};
  m_capSigmaH = 1.6 * sigmaFront;
  m_capSigmaZ = 0.9 * sigmaFront;
  m_capAmp = 1.3 * std::pow(params.radius0 / sigmaFront, 1.2);
}

PlumeState::Slice PlumeState::slice(double z) const {
  Slice s;
  const double h = std::max(z - m_source.z, 0.0);
  const double sigma = m_params.radius0 + m_params.spread * h;
  s.cx = m_source.x + m_params.drift * std::pow(h, 1.3);
  s.cy = m_source.y + kSway * std::sin(2.5 * h - 0.8 * m_t) * std::min(1.0, h / 0.2);
  s.stemInvTwoSigma2 = 1.0 / (2 * sigma * sigma);
  // Peak falls as the cross-section grows; the stem fades out just under the front (the cap
  // takes over) and just under the source.
  s.stemAmp = std::pow(m_params.radius0 / sigma, 1.5) * (1 - smoothstep(m_front - 0.1, m_front + 0.02, h));
  if (z < m_source.z) s.stemAmp *= std::exp(-0.5 * std::pow((m_source.z - z) / (0.5 * kSourceDepth), 2));
  return s;
}

double PlumeState::density(const Slice& s, const Vec3& p) const {
  if (p.z < m_floor) return 0;
  const double dx = p.x - s.cx, dy = p.y - s.cy;
  const double stem = s.stemAmp * std::exp(-(dx * dx + dy * dy) * s.stemInvTwoSigma2);
  const Vec3 c = p - m_capCentre;
  const double cap = m_capAmp * std::exp(-0.5 * ((c.x * c.x + c.y * c.y) / (m_capSigmaH * m_capSigmaH) +
                                                 c.z * c.z / (m_capSigmaZ * m_capSigmaZ)));
  const double zeta = p.z - kUpdraft * m_t;
  const double turbulence = 1 +
                            0.25 * std::sin(9.1 * p.x + 4.3 * p.y + 11.0 * zeta) *
                                std::sin(5.3 * p.x - 8.7 * p.y + 7.0 * zeta + 1.3) +
                            0.15 * std::sin(17.0 * p.x - 13.0 * p.y + 23.0 * zeta + 0.7);
  return (stem + cap) * turbulence;
}

double PlumeState::density(const Vec3& p) const { return density(slice(p.z), p); }

Box3 PlumeState::bounds() const {
  // 3.5 sigma of the widest part (the cap) keeps everything outside below the threshold:
  // 1.82 exp(-3.5^2 / 2) < 0.005.
  const double m = 3.5 * m_capSigmaH;
  Box3 b;
  b.lo = {m_source.x - m, m_source.y - kSway - m, m_floor};
  b.hi = {m_capCentre.x + m, m_source.y + kSway + m, m_capCentre.z + 3.5 * m_capSigmaZ};
  return b;
}

openvdb::FloatGrid::Ptr makePlumeGrid(const PlumeState& state, const PlumeParams& params) {
  openvdb::FloatGrid::Ptr grid = openvdb::FloatGrid::create(0.0f);
  grid->setName("density");
  grid->setGridClass(openvdb::GRID_FOG_VOLUME);
  grid->setTransform(openvdb::math::Transform::createLinearTransform(params.voxelSize));
  grid->insertMeta("time", openvdb::FloatMetadata(float(state.m_t)));
  const Box3 b = state.bounds();
  const double h = params.voxelSize;
  const int lo[3] = {int(std::floor(b.lo.x / h)), int(std::floor(b.lo.y / h)), int(std::ceil(b.lo.z / h))};
  const int hi[3] = {int(std::ceil(b.hi.x / h)), int(std::ceil(b.hi.y / h)), int(std::ceil(b.hi.z / h))};
  openvdb::FloatGrid::Accessor acc = grid->getAccessor();
  for (int k = lo[2]; k <= hi[2]; ++k) {
    const double z = k * h;
    const PlumeState::Slice s = state.slice(z);
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) {
        const double d = state.density(s, {i * h, j * h, z});
        if (d > params.threshold) acc.setValueOn(openvdb::Coord(i, j, k), float(d));
      }
  }
  return grid;
}

}  // namespace voxsurf::plume
