#include "screwmesh/export/write_motion_glb.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include <Eigen/Geometry>

#include "glb_builder.h"
#include "screwmesh/core/error.h"
#include "screwmesh/export/remove_degenerate_triangles.h"
#include "root_name.h"

namespace screwmesh::export_ {
namespace {

// The key values of one part as the file stores them: translation (m) and rotation (x, y, z, w).
struct PartKeys {
  std::vector<std::array<float, 3>> translation;
  std::vector<std::array<float, 4>> rotation;
};

// "key k, part 'name'", for messages.
std::string key_of(std::size_t k, const core::Part& part) {
  return "key " + std::to_string(k) + ", part '" + part.name + "'";
}

// Refuses what no file can hold: no parts, unnamed or equal names, keys that do not match.
void check_inputs(std::span<const core::Part> parts, const PartsMotion& motion, const std::filesystem::path& path) {
  const std::string where = path.string() + ": ";
  if (parts.empty()) throw core::OutputError(where + "no parts to write");
  std::set<std::string> names;
  for (const core::Part& part : parts) {
    if (part.name.empty()) throw core::OutputError(where + "a part has no name");
    if (!names.insert(part.name).second) throw core::OutputError(where + "two parts are named '" + part.name + "'");
    if (!part.color.allFinite()) throw core::OutputError("part '" + part.name + "': colour is not finite");
  }
  if (motion.times_s.empty()) throw core::OutputError(where + "the motion has no key");
  if (motion.poses.size() != motion.times_s.size())
    throw core::OutputError(where + std::to_string(motion.times_s.size()) + " key times but " +
                      std::to_string(motion.poses.size()) + " keys of poses");
  for (std::size_t k = 0; k < motion.poses.size(); ++k) {
    if (motion.poses[k].size() != parts.size())
      throw core::OutputError(where + "key " + std::to_string(k) + " has " + std::to_string(motion.poses[k].size()) +
                        " poses for " + std::to_string(parts.size()) + " parts");
    if (!std::isfinite(motion.times_s[k])) throw core::OutputError(where + "key " + std::to_string(k) + ": time is not finite");
    if (k && !(float(motion.times_s[k]) > float(motion.times_s[k - 1])))
      throw core::OutputError(where + "key " + std::to_string(k) + ": time does not increase (as a float)");
  }
}

// Part i's keys: translations in metres, rotations as unit quaternions, each on the side of the
// previous one (q and −q are one rotation; LINEAR interpolation between opposite signs would turn
// the long way round).
PartKeys part_keys(const PartsMotion& motion, std::size_t i, const core::Part& part) {
  PartKeys out;
  Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
  for (std::size_t k = 0; k < motion.poses.size(); ++k) {
    const geom::RigidTransform& pose = motion.poses[k][i];
    const geom::Mat3& r = pose.rotation;
    if (!r.allFinite() || !pose.translation.allFinite())
      throw core::OutputError(key_of(k, part) + ": pose is not finite");
    if ((r.transpose() * r - geom::Mat3::Identity()).cwiseAbs().maxCoeff() > 1e-6 || r.determinant() < 0)
      throw core::OutputError(key_of(k, part) + ": pose is not a rotation");
    Eigen::Quaterniond q(r);
    q.normalize();
    if (q.dot(previous) < 0) q.coeffs() = -q.coeffs();
    previous = q;
    const geom::Vec3 t = pose.translation * kGlbMetresPerMillimetre;
    out.translation.push_back({float(t.x()), float(t.y()), float(t.z())});
    out.rotation.push_back({float(q.x()), float(q.y()), float(q.z()), float(q.w())});
  }
  return out;
}

// The shift, in metres and the model's axes, that puts the motion's lowest point over every key on
// the ground (z = 0) and the middle of its extent in x and y over the origin: where Blender's and
// three.js's ground grid and orbit centre are. The build pose sat 27 mm below the ground.
geom::Vec3 placement_m(std::span<const core::Part> parts, const PartsMotion& motion) {
  geom::Vec3 lo = geom::Vec3::Constant(INFINITY), hi = geom::Vec3::Constant(-INFINITY);
  for (const auto& key : motion.poses)
    for (std::size_t i = 0; i < parts.size(); ++i)
      for (const geom::Vec3& v : parts[i].mesh.vertices) {
        const geom::Vec3 p = key[i].apply_point(v);
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
  return kGlbMetresPerMillimetre * geom::Vec3(-0.5 * (lo.x() + hi.x()), -0.5 * (lo.y() + hi.y()), -lo.z());
}

std::string motion_json(std::span<const core::Part> parts, const PartsMotion& motion, const std::string& animation,
                        const std::string& root, GlbBuffers& b) {
  GlbScene scene;
  GlbJson samplers = GlbJson::array(), channels = GlbJson::array();
  std::vector<float> times;
  for (const double t : motion.times_s) times.push_back(float(t));
  // Meshes first, then the animation data: the BIN chunk holds positions and indices of every
  // part, then the times, then each part's translations and rotations.
  for (std::size_t i = 0; i < parts.size(); ++i) {
    scene.materials.push_back(glb_material(parts[i]));
    scene.meshes.push_back({{"name", parts[i].name}, {"primitives", GlbJson::array({glb_primitive(parts[i].mesh, int(i), b)})}});
  }
  const int input = b.accessor(b.view(times.data(), 4 * times.size(), 0), kGlbFloat, times.size(), "SCALAR",
                               {{"min", GlbJson::array({times.front()})}, {"max", GlbJson::array({times.back()})}});
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const PartKeys keys = part_keys(motion, i, parts[i]);
    const std::size_t n = times.size(), node = i + 1;
    const int translation = b.accessor(b.view(keys.translation.data(), 12 * n, 0), kGlbFloat, n, "VEC3");
    const int rotation = b.accessor(b.view(keys.rotation.data(), 16 * n, 0), kGlbFloat, n, "VEC4");
    scene.nodes.push_back({{"name", parts[i].name},
                           {"mesh", i},
                           {"rotation", keys.rotation.front()},
                           {"translation", keys.translation.front()}});
    for (const auto& [accessor, what] : {std::pair{translation, "translation"}, std::pair{rotation, "rotation"}}) {
      channels.push_back({{"sampler", samplers.size()}, {"target", {{"node", node}, {"path", what}}}});
      samplers.push_back({{"input", input}, {"interpolation", "LINEAR"}, {"output", accessor}});
    }
  }
  scene.extra["animations"] =
      GlbJson::array({{{"name", animation}, {"channels", std::move(channels)}, {"samplers", std::move(samplers)}}});
  // The placement turned as the root turns the model, (x, y, z) ↦ (x, z, −y).
  const geom::Vec3 s = placement_m(parts, motion);
  const float shift[3] = {float(s.x()), float(s.z()), float(-s.y())};
  return glb_dump(glb_document(root, shift, scene, b));
}

}  // namespace

std::size_t write_motion_glb(std::span<const core::Part> parts, const PartsMotion& motion, const std::string& animation,
                             const std::filesystem::path& path, core::AtomicOutput& out) {
  check_inputs(parts, motion, path);
  // The meshes as write_mesh stores them (remove_degenerate_triangles), copied only when needed.
  std::vector<core::Part> copies;
  bool clean = true;
  for (const core::Part& part : parts) clean = has_nothing_to_remove(part.mesh, part.name) && clean;
  if (!clean)
    for (const core::Part& part : parts)
      copies.push_back({part.name, remove_degenerate_triangles(part.mesh, part.name), part.color});
  const std::span<const core::Part> ready = clean ? parts : std::span<const core::Part>(copies);
  std::size_t triangles = 0;
  for (const core::Part& part : ready) {
    if (part.mesh.empty()) throw core::OutputError("part '" + part.name + "': no triangle to write");
    triangles += part.mesh.triangle_count();
  }
  GlbBuffers b;
  write_glb_container(motion_json(ready, motion, animation, root_name(ready, path), b), b.bin(),
                      out.temporary_for(path), path);
  return triangles;
}

}  // namespace screwmesh::export_
