#pragma once
// Internal: the renderer's only door to Embree traversal — ray packets of the width W the
// device traces natively (4, 8 or 16), rays counted, and (for the benchmark) every packet
// logged so that traversal alone can be replayed.
#include <embree3/rtcore.h>
#include <xmmintrin.h>
#include <pmmintrin.h>

#include <bit>
#include <cstdint>
#include <limits>
#include <vector>

namespace screwmesh::raytrace {

// Flush-to-zero and denormals-are-zero for the scope (Embree's traversal wants them in every
// thread that traces, docs/dependencies.md); the caller's MXCSR is restored after, so TBB workers that later
// run other code (CGAL's interval arithmetic) see their own floating-point mode.
class DenormalsOff {
 public:
  DenormalsOff() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | 0x8040u); }
  ~DenormalsOff() { _mm_setcsr(saved_); }
  DenormalsOff(const DenormalsOff&) = delete;
  DenormalsOff& operator=(const DenormalsOff&) = delete;

 private:
  unsigned saved_;
};

// A W-wide packet and its valid mask. alignas(64) puts the mask at 64 and the rays at 4·W
// bytes: the 16/32/64-byte alignment Embree's 4/8/16-wide calls require.
template <int W>
struct alignas(64) IntersectPacket {
  int valid[W];
  RTCRayHitNt<W> rayhit;
};
template <int W>
struct alignas(64) OccludedPacket {
  int valid[W];
  RTCRayNt<W> ray;
};

// a where the mask m is all ones, b where it is zero. Bitwise: GCC turns a row of ternaries on
// one condition into a branch around the stores, which keeps a loop over lanes out of vector
// registers.
inline float select(std::uint32_t m, float a, float b) {
  return std::bit_cast<float>((std::bit_cast<std::uint32_t>(a) & m) | (std::bit_cast<std::uint32_t>(b) & ~m));
}

// Lane i of a closest-hit packet: the ray (o, d) over [0, ∞), no hit yet; or inactive, without
// a branch. An inactive lane has every field defined and tfar = −∞: where a packet is not
// native to the ISA, Embree splits it by tnear ≤ tfar rather than by the mask, so a lane of
// garbage would be traced (an assertion in bvh_intersector_hybrid on AVX2 machines).
template <int W>
inline void set_lane(IntersectPacket<W>& p, int i, bool active, float ox, float oy, float oz,
                     float dx, float dy, float dz) {
  constexpr float inf = std::numeric_limits<float>::infinity();
  const std::uint32_t m = 0u - std::uint32_t(active);
  RTCRayHitNt<W>& rh = p.rayhit;
  p.valid[i] = -int(active);
  RTCRayNt<W>& r = rh.ray;
  r.org_x[i] = select(m, ox, 0.0f), r.org_y[i] = select(m, oy, 0.0f), r.org_z[i] = select(m, oz, 0.0f);
  r.dir_x[i] = select(m, dx, 0.0f), r.dir_y[i] = select(m, dy, 0.0f), r.dir_z[i] = select(m, dz, 1.0f);
  r.tnear[i] = 0.0f, r.tfar[i] = select(m, inf, -inf), r.time[i] = 0.0f;
  r.mask[i] = m, r.id[i] = unsigned(i), r.flags[i] = 0;
  rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID, rh.hit.primID[i] = RTC_INVALID_GEOMETRY_ID;
  for (int l = 0; l < RTC_MAX_INSTANCE_LEVEL_COUNT; ++l) rh.hit.instID[l][i] = RTC_INVALID_GEOMETRY_ID;
  rh.hit.Ng_x[i] = rh.hit.Ng_y[i] = rh.hit.Ng_z[i] = rh.hit.u[i] = rh.hit.v[i] = 0.0f;
}

// The W-wide Embree calls (RTCRayHitNt<W> has the layout of RTCRayHit4/8/16).
template <int W>
inline void embree_intersect(const int* valid, RTCScene s, RTCIntersectContext* c, RTCRayHitNt<W>* rh) {
  if constexpr (W == 4) rtcIntersect4(valid, s, c, reinterpret_cast<RTCRayHit4*>(rh));
  else if constexpr (W == 8) rtcIntersect8(valid, s, c, reinterpret_cast<RTCRayHit8*>(rh));
  else rtcIntersect16(valid, s, c, reinterpret_cast<RTCRayHit16*>(rh));
}
template <int W>
inline void embree_occluded(const int* valid, RTCScene s, RTCIntersectContext* c, RTCRayNt<W>* r) {
  if constexpr (W == 4) rtcOccluded4(valid, s, c, reinterpret_cast<RTCRay4*>(r));
  else if constexpr (W == 8) rtcOccluded8(valid, s, c, reinterpret_cast<RTCRay8*>(r));
  else rtcOccluded16(valid, s, c, reinterpret_cast<RTCRay16*>(r));
}

// The packets one tile traced, in order.
template <int W>
struct TileRays {
  std::vector<IntersectPacket<W>> intersect;
  std::vector<OccludedPacket<W>> occluded;
  std::vector<std::uint8_t> coherent;  // per intersect packet
};

struct RayCounts {
  std::uint64_t camera = 0, shadow = 0, occlusion = 0;
};

template <int W>
class Tracer {
 public:
  Tracer(RTCScene scene, TileRays<W>* log) : scene_(scene), log_(log) {}

  // Closest hits of the valid lanes (camera rays: coherent).
  void intersect(IntersectPacket<W>& p, bool coherent, std::uint64_t& counter) {
    counter += count(p.valid);
    if (log_) log_->intersect.push_back(p), log_->coherent.push_back(coherent);
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    if (coherent) ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    embree_intersect<W>(p.valid, scene_, &ctx, &p.rayhit);
  }
  // Any hit of the valid lanes: tfar becomes −∞ where the segment is blocked.
  void occluded(OccludedPacket<W>& p, std::uint64_t& counter) {
    const int n = count(p.valid);
    if (n == 0) return;
    counter += n;
    if (log_) log_->occluded.push_back(p);
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    embree_occluded<W>(p.valid, scene_, &ctx, &p.ray);
  }
  RayCounts counts;

 private:
  static int count(const int* valid) {
    int n = 0;
    for (int i = 0; i < W; ++i) n += valid[i] != 0;
    return n;
  }
  RTCScene scene_;
  TileRays<W>* log_;
};

}  // namespace screwmesh::raytrace
