// Scene: validation, smooth corner normals, and the Embree geometries.
#include "screwmesh/raytrace/scene.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "scene_data.h"
#include "tube_mesh.h"
#include "screwmesh/core/angle_units.h"
#include "screwmesh/core/error.h"
#include "screwmesh/geom/vec.h"
#include "screwmesh/core/part.h"

namespace screwmesh::raytrace {

void check_embree(RTCDevice device, const char* what) {
  const RTCError e = rtcGetDeviceError(device);
  if (e != RTC_ERROR_NONE)
    throw core::Error(core::ErrorKind::internal,
                      std::string("Embree: ") + what + " failed (error " + std::to_string(int(e)) + ")");
}

namespace {

bool finite(const Vec3& v) { return v.allFinite(); }

void check_color(const Vec3& c, const std::string& field) {
  if (!finite(c) || (c.array() < 0).any() || (c.array() > 1).any())
    throw core::InputError(field, "colour components must be in [0, 1]");
}

// Per-corner normals: at each corner, the angle-weighted mean of the normals of the faces
// around the vertex that meet this corner's face at less than the smoothing angle.
std::vector<float> corner_normals(const core::TriangleMesh& m, double smooth_angle_deg) {
  const std::size_t nt = m.triangles.size(), nv = m.vertices.size();
  std::vector<Vec3> face(nt);
  std::vector<std::array<double, 3>> angle(nt);
  std::vector<std::uint32_t> start(nv + 1, 0), incident(3 * nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tri = m.triangles[t];
    const Vec3 a = m.vertices[tri[0]], b = m.vertices[tri[1]], c = m.vertices[tri[2]];
    const Vec3 n = (b - a).cross(c - a);
    face[t] = n.norm() > 0 ? Vec3(n.normalized()) : Vec3::Zero();
    const Vec3 p[3] = {a, b, c};
    for (int k = 0; k < 3; ++k) {
      const Vec3 e1 = p[(k + 1) % 3] - p[k], e2 = p[(k + 2) % 3] - p[k];
      angle[t][k] = std::atan2(e1.cross(e2).norm(), e1.dot(e2));
      ++start[tri[k] + 1];
    }
  }
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) incident[fill[m.triangles[t][k]]++] = std::uint32_t(3 * t + k);

  const double cos_smooth = std::cos(smooth_angle_deg * core::kRadiansPerDegree);
  std::vector<float> out(9 * nt);
  for (std::size_t t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = m.triangles[t][k];
      Vec3 n = Vec3::Zero();
      for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) {
        const std::uint32_t ot = incident[i] / 3, ok = incident[i] % 3;
        if (face[ot].dot(face[t]) >= cos_smooth) n += angle[ot][ok] * face[ot];
      }
      n = n.norm() > 0 ? Vec3(n.normalized()) : face[t];
      for (int j = 0; j < 3; ++j) out[9 * t + 3 * k + j] = float(n[j]);
    }
  }
  return out;
}

void validate_part(const core::Part& part, std::size_t i) {
  const std::string field = core::element("parts", i);
  check_color(part.color, field + ".color");
  for (std::size_t v = 0; v < part.mesh.vertices.size(); ++v)
    if (!finite(part.mesh.vertices[v]))
      throw core::InputError(core::element(field + ".mesh.vertices", v),
                             "coordinates must be finite");
  for (std::size_t t = 0; t < part.mesh.triangles.size(); ++t)
    for (std::uint32_t idx : part.mesh.triangles[t])
      if (idx >= part.mesh.vertices.size())
        throw core::InputError(core::element(field + ".mesh.triangles", t),
                               "vertex index " + std::to_string(idx) + " out of range");
}

void validate_line(const Polyline& line, std::size_t i) {
  const std::string field = core::element("lines", i);
  if (line.points.size() < 2) throw core::InputError(field + ".points", "needs at least 2 points");
  for (std::size_t p = 0; p < line.points.size(); ++p)
    if (!finite(line.points[p]))
      throw core::InputError(core::element(field + ".points", p),
                             "coordinates must be finite");
  if (!std::isfinite(line.radius) || line.radius < 0)
    throw core::InputError(field + ".radius", "must be finite and >= 0");
  check_color(line.color, field + ".color");
}

// measure_hit's table (SceneObject::planes), in double then rounded once. A degenerate triangle
// gets +z and zero gradients: Embree does not report hits on it anyway.
std::vector<float> triangle_planes(const std::vector<float>& positions, const std::vector<std::uint32_t>& indices) {
  std::vector<float> planes;
  planes.reserve(indices.size() * 4);
  const auto corner = [&](std::uint32_t i) { return Vec3(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]); };
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const Vec3 a = corner(indices[t]), e1 = corner(indices[t + 1]) - a, e2 = corner(indices[t + 2]) - a;
    const Vec3 n = e1.cross(e2);
    const double d00 = e1.dot(e1), d01 = e1.dot(e2), d11 = e2.dot(e2), det = d00 * d11 - d01 * d01;
    const bool flat = !(n.norm() > 0 && det > 0);
    const Vec3 unit = flat ? Vec3::UnitZ() : Vec3(n.normalized());
    const Vec3 gu = flat ? Vec3::Zero() : Vec3((d11 * e1 - d01 * e2) / det);
    const Vec3 gv = flat ? Vec3::Zero() : Vec3((d00 * e2 - d01 * e1) / det);
    for (const Vec3* v : {&a, &unit, &gu, &gv})
      for (int j = 0; j < 3; ++j) planes.push_back(float((*v)[j]));
  }
  return planes;
}

// Occlusion rays (shadows, ambient occlusion) pass through a see-through part: its hits are
// refused, so the traversal goes on to whatever lies beyond.
void pass_through(const RTCFilterFunctionNArguments* args) {
  for (unsigned i = 0; i < args->N; ++i) args->valid[i] = 0;
}

// The object's triangles (its own positions and indices) as Embree geometry geomID = its index.
void attach(Scene::Impl& s, SceneObject o) {
  o.planes = triangle_planes(o.positions, o.indices);
  RTCGeometry g = rtcNewGeometry(s.device.impl().handle, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), o.positions.size() / 3));
  std::copy(o.positions.begin(), o.positions.end(), v);
  auto* idx = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t), o.indices.size() / 3));
  std::copy(o.indices.begin(), o.indices.end(), idx);
  if (o.opacity < 1.0f) rtcSetGeometryOccludedFilterFunction(g, pass_through);
  rtcCommitGeometry(g);
  rtcAttachGeometryByID(s.scene, g, unsigned(s.objects.size()));
  rtcReleaseGeometry(g);
  s.objects.push_back(std::move(o));
}

void add_part(Scene::Impl& s, const core::Part& part, double smooth_angle_deg, float opacity) {
  const auto& m = part.mesh;
  SceneObject o;
  for (const Vec3& p : m.vertices)
    for (int j = 0; j < 3; ++j) o.positions.push_back(float(p[j]));
  for (const auto& t : m.triangles) o.indices.insert(o.indices.end(), t.begin(), t.end());
  for (int j = 0; j < 3; ++j) o.color[j] = float(part.color[j]);
  o.corner_normals = corner_normals(m, smooth_angle_deg);
  o.opacity = opacity;
  attach(s, std::move(o));
  s.triangles += m.triangles.size();
}

// All polylines as one triangle geometry of tubes (tube_mesh.h). Each segment and each point
// (its ball) is a segment of the tables the shading projects onto the exact tube.
void add_tubes(Scene::Impl& s, const std::vector<Polyline>& lines, double auto_radius) {
  SceneObject o;
  o.is_tubes = true;
  TubeTriangles t;
  const auto add_segment = [&](std::size_t line, const Vec3& a, const Vec3& b, float r) {
    o.segment_line.push_back(std::uint32_t(line));
    for (const Vec3* e : {&a, &b})
      for (int j = 0; j < 3; ++j) o.segment_ends.push_back(float((*e)[j]));
    o.segment_radius.push_back(r);
    return std::uint32_t(o.segment_radius.size() - 1);
  };
  for (std::size_t li = 0; li < lines.size(); ++li) {
    const Polyline& l = lines[li];
    const float r = float(l.radius > 0 ? l.radius : auto_radius);
    for (std::size_t p = 0; p + 1 < l.points.size(); ++p)
      append_cylinder(t, l.points[p], l.points[p + 1], r, add_segment(li, l.points[p], l.points[p + 1], r));
    for (const Vec3& p : l.points) append_ball(t, p, r, add_segment(li, p, p, r));
    for (int j = 0; j < 3; ++j) o.line_colors.push_back(float(l.color[j]));
    s.segments += l.points.size() - 1;
  }
  o.positions = std::move(t.vertices);
  o.indices = std::move(t.indices);
  o.triangle_segment = std::move(t.segment);
  attach(s, std::move(o));
}

}  // namespace

Scene::Scene(std::vector<core::Part> parts, std::vector<Polyline> lines, double smooth_angle_deg,
             const Device& device, const std::vector<double>& opacity)
    : impl_(std::make_unique<Impl>(device)) {
  for (std::size_t i = 0; i < parts.size(); ++i) validate_part(parts[i], i);
  if (!opacity.empty() && opacity.size() != parts.size())
    throw core::InputError("opacity", "needs one value a part (" + std::to_string(parts.size()) + ")");
  for (std::size_t i = 0; i < opacity.size(); ++i)
    if (!(opacity[i] > 0 && opacity[i] <= 1)) throw core::InputError(core::element("opacity", i), "must be in (0, 1]");
  for (std::size_t i = 0; i < lines.size(); ++i) validate_line(lines[i], i);
  Impl& s = *impl_;
  for (const auto& p : parts)
    if (!p.mesh.empty())
      for (const auto& v : p.mesh.vertices) s.bounds.extend(v);
  for (const auto& l : lines)
    for (const auto& p : l.points) s.bounds.extend(p);
  const double auto_radius = 0.003 * s.bounds.diagonal();

  s.scene = rtcNewScene(s.device.impl().handle);
  rtcSetSceneBuildQuality(s.scene, RTC_BUILD_QUALITY_HIGH);
  // Watertight triangle tests: a corner ray through a shared edge must not slip between the two
  // triangles, which would print a speck of silhouette line in the middle of a smooth surface.
  rtcSetSceneFlags(s.scene, RTC_SCENE_FLAG_ROBUST);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const core::Part& p = parts[i];
    if (p.mesh.empty()) continue;
    add_part(s, p, smooth_angle_deg, opacity.empty() ? 1.0f : float(opacity[i]));
    s.framing.insert(s.framing.end(), p.mesh.vertices.begin(), p.mesh.vertices.end());
  }
  if (!lines.empty()) add_tubes(s, lines, auto_radius);
  for (const auto& l : lines) {
    const double r = l.radius > 0 ? l.radius : auto_radius;
    for (const auto& p : l.points)
      for (int axis = 0; axis < 3; ++axis)
        for (double sign : {-r, r}) s.framing.push_back(p + sign * Vec3::Unit(axis));
  }
  rtcCommitScene(s.scene);
  check_embree(s.device.impl().handle, "building the scene");
  s.bounds = Bounds3{};
  for (const auto& p : s.framing) s.bounds.extend(p);
}

Scene::~Scene() = default;
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;

const Bounds3& Scene::bounds() const { return impl_->bounds; }
const std::vector<Vec3>& Scene::framing_points() const { return impl_->framing; }
std::size_t Scene::triangle_count() const { return impl_->triangles; }
std::size_t Scene::segment_count() const { return impl_->segments; }

}  // namespace screwmesh::raytrace
