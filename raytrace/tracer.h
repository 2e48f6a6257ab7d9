#pragma once
// Internal: the renderer's only door to Embree traversal — 16-ray packets, rays counted, and
// (for the benchmark) every packet logged so that traversal alone can be replayed.
#include <embree3/rtcore.h>
#include <xmmintrin.h>
#include <pmmintrin.h>

#include <cstdint>
#include <vector>

namespace screwmesh::raytrace {

constexpr int kLanes = 16;

// Flush-to-zero and denormals-are-zero for the scope (Embree's traversal wants them in every
// thread that traces, STACK.md); the caller's MXCSR is restored after, so TBB workers that later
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

struct alignas(64) IntersectPacket {
  int valid[kLanes];
  RTCRayHit16 rayhit;
};
struct alignas(64) OccludedPacket {
  int valid[kLanes];
  RTCRay16 ray;
};

// Lane i of a closest-hit packet: the ray (o, d) over [0, ∞), no hit yet.
inline void set_lane(RTCRayHit16& rh, int i, float ox, float oy, float oz, float dx, float dy,
                     float dz) {
  rh.ray.org_x[i] = ox, rh.ray.org_y[i] = oy, rh.ray.org_z[i] = oz;
  rh.ray.dir_x[i] = dx, rh.ray.dir_y[i] = dy, rh.ray.dir_z[i] = dz;
  rh.ray.tnear[i] = 0.0f, rh.ray.tfar[i] = __builtin_inff();
  rh.ray.time[i] = 0.0f, rh.ray.mask[i] = 0xffffffffu, rh.ray.id[i] = unsigned(i);
  rh.ray.flags[i] = 0;
  rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID, rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
}

// The packets one tile traced, in order.
struct TileRays {
  std::vector<IntersectPacket> intersect;
  std::vector<OccludedPacket> occluded;
  std::vector<std::uint8_t> coherent;  // per intersect packet
};

struct RayCounts {
  std::uint64_t camera = 0, shadow = 0, occlusion = 0;
};

class Tracer {
 public:
  Tracer(RTCScene scene, TileRays* log) : scene_(scene), log_(log) {}

  // Closest hits of the valid lanes (camera rays: coherent).
  void intersect(IntersectPacket& p, bool coherent, std::uint64_t& counter) {
    counter += count(p.valid);
    if (log_) log_->intersect.push_back(p), log_->coherent.push_back(coherent);
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    if (coherent) ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcIntersect16(p.valid, scene_, &ctx, &p.rayhit);
  }
  // Any hit of the valid lanes: tfar becomes −∞ where the segment is blocked.
  void occluded(OccludedPacket& p, std::uint64_t& counter) {
    const int n = count(p.valid);
    if (n == 0) return;
    counter += n;
    if (log_) log_->occluded.push_back(p);
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    rtcOccluded16(p.valid, scene_, &ctx, &p.ray);
  }
  RayCounts counts;

 private:
  static int count(const int* valid) {
    int n = 0;
    for (int i = 0; i < kLanes; ++i) n += valid[i] != 0;
    return n;
  }
  RTCScene scene_;
  TileRays* log_;
};

}  // namespace screwmesh::raytrace
