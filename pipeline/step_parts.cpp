#include "step_parts.h"

#include <algorithm>
#include <map>

#include "screwmesh/cad/step_writer.h"
#include "screwmesh/core/error.h"
#include "screwmesh/geom/link_solid.h"

namespace screwmesh::pipeline {
namespace {

// Why a solid has no exact B-rep, or "" when it has one.
std::string inexact(Solid solid) {
  using enum Solid;
  for (const Solid exact : {links, assembly, print, tetrahedron, clearance_coupon, kit, mjcf})  // mjcf writes no part file
    if (solid == exact) return "";
  if (solid == cylindroid || solid == cylindroid_strings)
    return "its surface (Ramahi-Tokad eq. 38) is no plane, cylinder or cone, and no B-spline of it is made";
  return "its exact B-rep is not built yet (links, assembly, print, tetrahedron, clearance-coupon and kit have one)";
}

}  // namespace

void refuse_inexact_solids(const Job& job) {
  if (std::find(job.formats.begin(), job.formats.end(), export_::MeshFormat::step) == job.formats.end()) return;
  for (const Solid solid : job.model.solids)
    if (const std::string why = inexact(solid); !why.empty())
      throw core::InputError("formats", "\"step\" cannot write solid \"" + std::string(solid_name(solid)) + "\": " + why);
}

void add_exact_links(Model& m, const mesh::BennettLinkParts& links, const std::array<geom::Line, 4>& assembled_axes) {
  std::vector<cad::StepSolid> assembly;
  for (int i = 0; i < 4; ++i) {
    const std::string name = "link-" + std::to_string(i + 1);
    const geom::ExactSolid s = geom::link_solid(links.layout, i);
    m.exact[name] = {{name, s}};
    assembly.push_back({name, s, mesh::link_motion(links, i, assembled_axes)});
  }
  m.exact["assembly"] = std::move(assembly);
}

geom::ExactSolid exact_polyhedron(const core::TriangleMesh& mesh) {
  geom::PlanarPolyhedron p{mesh.vertices, {}};
  for (const auto& t : mesh.triangles) p.faces.push_back({int(t[0]), int(t[1]), int(t[2])});
  geom::ExactSolid s;
  s.polyhedra.push_back(std::move(p));
  return s;
}

std::vector<cad::StepSolid> exact_coupon(const std::vector<mesh::CouponJoint>& joints) {
  std::vector<cad::StepSolid> out;
  for (std::size_t k = 0; k < joints.size(); ++k) {
    out.push_back({"pin-" + std::to_string(k + 1), joints[k].pin});
    out.push_back({"ring-" + std::to_string(k + 1), joints[k].ring});
  }
  return out;
}

std::vector<cad::StepSolid> exact_print(const LinkageMotion& motion, const std::array<geom::RigidTransform, 4>& moves) {
  std::vector<cad::StepSolid> out;
  for (int i = 0; i < 4; ++i) out.push_back({"link-" + std::to_string(i + 1), motion.exact[i], moves[i]});
  return out;
}

void move_exact(Model& m, const std::vector<geom::RigidTransform>& moves) {
  for (std::size_t i = 0; i < moves.size() && i < m.parts.size(); ++i)
    if (const auto it = m.exact.find(m.parts[i].name); it != m.exact.end())
      for (cad::StepSolid& s : it->second) s.placement = moves[i] * s.placement;
}

}  // namespace screwmesh::pipeline
