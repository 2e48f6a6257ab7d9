#pragma once
// write_motion_glb: parts and a keyed rigid motion of each, as one animated glTF binary (.glb) —
// the file a person opens in Blender or three.js to watch a linkage move (docs/cli.md, motion.glb).
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "screwmesh/core/atomic_output.h"
#include "screwmesh/core/part.h"
#include "screwmesh/geom/rigid_transform.h"

namespace screwmesh::export_ {

// A keyed motion of parts: at key k, at time times_s[k] (seconds, finite, strictly increasing),
// part i stands at poses[k][i] applied to its stored (build-pose) mesh — a rigid motion in
// millimetres, in the model's frame (+Z up).
struct PartsMotion {
  std::vector<double> times_s;
  std::vector<std::vector<geom::RigidTransform>> poses;  // [key][part]
};

// Writes parts and their motion to path as a glb laid out as write_mesh's glb: a root node (named
// after the file's stem, "-scene" appended if a part has that name) that turns the model's +Z up to
// glTF's +Y up and moves the motion's lowest point over all keys onto the ground and the middle of
// its extent over the origin (the root's translation), under it one node per part named after it holding its mesh as write_mesh stores it
// (metres, the model's axes, the stored pose; the part's colour), so that with an identity pose a
// part lies exactly on its own .glb, moved by the root's translation. Each part node's own translation and rotation are key 0's
// pose (what a reader that does not play the animation shows), and one animation named
// `animation` keys every part node's translation (metres) and rotation (unit quaternion) with
// LINEAR samplers over one shared input of the key times: consecutive quaternions are on the same
// side (q_k · q_{k−1} ≥ 0), so that interpolation turns the short way and never spins. Key values
// are stored as floats. The bytes depend on the inputs alone. Staged into `out`: nothing appears
// until out.commit(). Returns the number of triangles written. Throws core::OutputError: no parts, an
// unnamed part or two of one name, geometry write_mesh refuses, no key, a key count or a key's
// part count that does not match, times not finite or not strictly increasing (as floats), a pose
// that is not finite or whose rotation is not orthonormal with det +1 (within 1e-6), a write failure.
std::size_t write_motion_glb(std::span<const core::Part> parts, const PartsMotion& motion, const std::string& animation,
                             const std::filesystem::path& path, core::AtomicOutput& out);

}  // namespace screwmesh::export_
