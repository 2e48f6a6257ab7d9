// The print stage: the assembled linkage posed and turned for one print-in-place job, the
// clearance coupon, and every part laid on the bed.
#include "print_model.h"

#include <algorithm>
#include <limits>

#include <tbb/parallel_for.h>

#include "step_parts.h"

#include "screwmesh/core/error.h"
#include "screwmesh/core/short_number.h"
#include "screwmesh/figures/figure_palette.h"
#include "screwmesh/mesh/bed_placement.h"
#include "screwmesh/mesh/clearance_coupon.h"
#include "screwmesh/mesh/link_collisions.h"
#include "screwmesh/mesh/print_analysis.h"
#include "screwmesh/mesh/print_orientation.h"
#include "screwmesh/mesh/transform_mesh.h"

namespace screwmesh::pipeline {
namespace {

constexpr int kKeysTried = 8;     // poses of the motion compared for the print
constexpr double kRowGap = 10.0;  // between neighbouring parts on the bed (mm)
const figures::FigurePalette kPalette;

// The four links at key k of the motion.
std::array<core::TriangleMesh, 4> links_at(const LinkageMotion& motion, std::size_t k) {
  std::array<core::TriangleMesh, 4> out;
  for (int i = 0; i < 4; ++i) out[i] = mesh::transform_mesh(motion.links[i].mesh, motion.poses[k][i]);
  return out;
}

core::TriangleMesh joined(const std::array<core::TriangleMesh, 4>& links) {
  core::TriangleMesh all;
  for (const auto& l : links) all = mesh::append_mesh(std::move(all), l);
  return all;
}

// One candidate pose of the print: the key and the orientation that needs the least support there.
struct PrintCandidate {
  std::size_t key = 0;
  mesh::PrintOrientation orientation;
};

// The four links as placed for the print, and each one's motion from the build pose.
struct PrintLayout {
  std::array<core::TriangleMesh, 4> links;
  std::array<geom::RigidTransform, 4> moves;
};

// The print: kKeysTried keys evenly spread over the motion (a full turn's last key repeats its
// first), each turned by print_orientation; the pose with the least overhang area (then the
// lowest) whose links do not collide.
PrintLayout print_of(const LinkageMotion& motion) {
  const std::size_t n = motion.theta_deg.size() - (motion.full_turn && motion.theta_deg.size() > 1 ? 1 : 0);
  std::vector<PrintCandidate> c;
  for (int i = 0; i < kKeysTried; ++i) {
    const std::size_t k = std::size_t(i) * n / kKeysTried;
    if (c.empty() || c.back().key != k) c.push_back({k, {}});
  }
  tbb::parallel_for(std::size_t(0), c.size(),
                    [&](std::size_t i) { c[i].orientation = mesh::print_orientation(joined(links_at(motion, c[i].key))); });
  std::sort(c.begin(), c.end(), [](const PrintCandidate& a, const PrintCandidate& b) {
    if (a.orientation.overhang_area != b.orientation.overhang_area)
      return a.orientation.overhang_area < b.orientation.overhang_area;
    if (a.orientation.height != b.orientation.height) return a.orientation.height < b.orientation.height;
    return a.key < b.key;
  });
  for (const PrintCandidate& p : c) {
    const auto links = links_at(motion, p.key);
    if (mesh::colliding_links(links).empty()) {
      PrintLayout placed;
      for (int i = 0; i < 4; ++i) {
        placed.links[i] = mesh::transform_mesh(links[i], p.orientation.placement);
        placed.moves[i] = p.orientation.placement * motion.poses[p.key][i];
      }
      return placed;
    }
  }
  throw core::InputError("solids", "\"print\": the links collide at every pose tried");
}

// The FDM physics of the placed links (mesh::analyze_print): the report, with the reason to
// write no print where a surface would fuse or sag onto another link (laid within 1 mm above
// it, steeper than 45°) or support would have to stand on another link.
PrintReport print_report(const std::array<core::TriangleMesh, 4>& links) {
  PrintReport r{mesh::analyze_print(std::vector<core::TriangleMesh>(links.begin(), links.end())), ""};
  std::string why;
  for (std::size_t i = 0; i < r.analysis.parts.size(); ++i) {
    const mesh::PartPrintability& p = r.analysis.parts[i];
    const std::string link = "link-" + std::to_string(i + 1);
    if (p.fused_mm2 > mesh::kAreaThreshold)
      why += "; " + link + " faces down within 0.4 mm above another link over " + core::short_number(p.fused_mm2) + " mm2 (it would fuse)";
    if (p.sag_mm2 > mesh::kAreaThreshold)
      why += "; " + link + " faces down within 1 mm above another link over " + core::short_number(p.sag_mm2) + " mm2 (it would sag onto it)";
    if (p.overhang_over_part_mm2 > mesh::kAreaThreshold)
      why += "; " + link + "'s support would stand on another link (" + core::short_number(p.overhang_over_part_mm2) + " mm2)";
  }
  if (!why.empty()) r.refusal = "no print-in-place layout prints: " + why.substr(2);
  return r;
}

bool makes(const Task& task, Solid solid) { return has_solid(kind_of(task).solids, solid); }

}  // namespace

bool is_print_solid(Solid solid) { return solid == Solid::print || solid == Solid::clearance_coupon; }

void add_print_parts(Model& m, const Task& task, const ModelOptions& options) {
  for (const Solid solid : options.solids) {
    if (solid == Solid::print) {
      if (!makes(task, Solid::print)) throw core::InputError("solids", "\"print\" needs a three-position task");
      if (!m.motion) throw core::InputError("solids", "\"print\": the links collide at every pose");
      const PrintLayout print = print_of(*m.motion);
      m.report.print = print_report(print.links);
      if (m.report.print->refusal.empty()) {  // written, in every format, or in none
        m.parts.push_back({"print", joined(print.links), kPalette.links[1]});
        m.exact["print"] = exact_print(*m.motion, print.moves);
      }
    } else if (solid == Solid::clearance_coupon) {
      // The coupon calibrates the radial clearance of the joints the links have: their axial gap.
      mesh::ClearanceCouponOptions o;
      o.chordal_error = options.chordal_error_mm;
      o.axial_gap = options.axial_clearance_mm;
      mesh::ClearanceCoupon coupon = mesh::clearance_coupon(o);
      m.parts.push_back({"clearance-coupon", std::move(coupon.mesh), kPalette.links[3]});
      m.exact["clearance-coupon"] = exact_coupon(coupon.joints);
    }
  }
}

std::vector<geom::RigidTransform> lay_parts_flat(std::vector<core::Part>& parts) {
  std::vector<geom::RigidTransform> flat(parts.size());
  tbb::parallel_for(std::size_t(0), parts.size(), [&](std::size_t i) {
    flat[i] = mesh::lay_flat(parts[i].mesh);
    parts[i].mesh = mesh::transform_mesh(std::move(parts[i].mesh), flat[i]);
  });
  return flat;
}

std::vector<geom::RigidTransform> arrange_on_bed(std::vector<core::Part>& parts) {
  // Side by side: each part's box from the previous one's end, then the row moved to the middle.
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<geom::Vec3> shift(parts.size(), geom::Vec3::Zero());
  double x = 0.0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    geom::Vec3 lo = geom::Vec3::Constant(inf), hi = -lo;
    for (const auto& v : parts[i].mesh.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    if (parts[i].mesh.vertices.empty()) continue;
    shift[i] = {x - lo.x(), -0.5 * (lo.y() + hi.y()), -lo.z()};
    x += hi.x() - lo.x() + kRowGap;
  }
  const double middle = 0.5 * (x - kRowGap);
  std::vector<geom::RigidTransform> moves;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    moves.push_back({geom::Mat3::Identity(), shift[i] - middle * geom::Vec3::UnitX()});
    parts[i].mesh = mesh::transform_mesh(std::move(parts[i].mesh), moves.back());
  }
  return moves;
}

}  // namespace screwmesh::pipeline
