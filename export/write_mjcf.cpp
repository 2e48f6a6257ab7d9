// The MJCF model of a Bennett linkage: a small writer of its own (the model is a few kilobytes of
// fixed shape), the meshes through write_mesh as binary STL in millimetres.
#include "screwmesh/export/write_mjcf.h"

#include <charconv>
#include <fstream>

#include "screwmesh/core/error.h"
#include "screwmesh/export/write_mesh.h"

namespace screwmesh::export_ {
namespace {

using geom::Vec3;

constexpr double kMetresPerMm = 1e-3;

// x in its shortest round-trip form: the same model, the same bytes.
std::string num(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x == 0.0 ? 0.0 : x);  // no "-0"
  return std::string(buf, r.ptr);
}
std::string vec(const Vec3& v, double k = 1.0) { return num(k * v.x()) + " " + num(k * v.y()) + " " + num(k * v.z()); }

// Contact bits: every piece has the common bit; a piece coaxial with joint k has joint k's bit
// instead as its type and every bit but that one as its affinity, so that two pieces at joint k
// (the ring of one neighbour round the pin, boss and head of the other) never meet, and every
// other pair of pieces of two links does. MuJoCo: two geoms collide when
// (contype₁ & conaffinity₂) | (contype₂ & conaffinity₁) ≠ 0.
constexpr int kCommonBit = 1;
constexpr int kAllBits = 0x1f;  // the common bit and joints 1-4
int joint_bit(int joint) { return 2 << joint; }
std::string contact_bits(const geom::LinkPiece& p) {
  if (p.joint < 0) return "contype=\"" + std::to_string(kCommonBit) + "\" conaffinity=\"" + std::to_string(kAllBits) + "\"";
  return "contype=\"" + std::to_string(joint_bit(p.joint)) + "\" conaffinity=\"" +
         std::to_string(kAllBits & ~joint_bit(p.joint)) + "\"";
}

// One convex piece as a primitive geom (metres): a flat cylinder, a capsule, or a ball.
std::string piece_geom(const geom::LinkPiece& p, const std::string& name) {
  const geom::ConvexPart& c = p.part;
  if (c.keeled()) throw core::OutputError("mjcf: piece " + name + " has a keel, which no MuJoCo primitive holds");
  std::string g = "<geom name=\"" + name + "\" class=\"piece\" " + contact_bits(p) + " ";
  const std::string size = num(kMetresPerMm * c.radius);
  if ((c.b - c.a).norm() == 0.0) return g + "type=\"sphere\" pos=\"" + vec(c.a, kMetresPerMm) + "\" size=\"" + size + "\"/>";
  return g + "type=\"" + (c.rounded ? "capsule" : "cylinder") + "\" fromto=\"" + vec(c.a, kMetresPerMm) + " " +
         vec(c.b, kMetresPerMm) + "\" size=\"" + size + "\"/>";
}

std::string inertial(const MjcfInertial& in) {
  if (!(in.mass_kg > 0.0)) throw core::OutputError("mjcf: a link without mass");
  const geom::Mat3 i = in.inertia_kg_mm2 * (kMetresPerMm * kMetresPerMm);  // kg·m²
  return "<inertial pos=\"" + vec(in.com_mm, kMetresPerMm) + "\" mass=\"" + num(in.mass_kg) + "\" fullinertia=\"" +
         num(i(0, 0)) + " " + num(i(1, 1)) + " " + num(i(2, 2)) + " " + num(i(0, 1)) + " " + num(i(0, 2)) + " " +
         num(i(1, 2)) + "\"/>";
}

// Link k's inertial, visual mesh and collision pieces, indented by `pad`.
std::string link_body_contents(const MjcfLink& l, const std::string& pad) {
  const Vec3& c = l.part.color;
  std::string s = pad + inertial(l.inertial) + "\n";
  s += pad + "<geom name=\"" + l.part.name + "\" class=\"visual\" mesh=\"" + l.part.name + "\" rgba=\"" + vec(c) + " 1\"/>\n";
  for (std::size_t p = 0; p < l.pieces.size(); ++p)
    s += pad + piece_geom(l.pieces[p], l.part.name + "-piece-" + std::to_string(p)) + "\n";
  return s;
}

std::string hinge(const MjcfLinkage& m, int k, const std::string& pad) {
  return pad + "<joint name=\"joint-" + std::to_string(k + 1) + "\" type=\"hinge\" pos=\"" +
         vec(m.joint_centre[k], kMetresPerMm) + "\" axis=\"" + vec(m.axes[k].direction) + "\"/>\n";
}

std::string header(const MjcfLinkage& m) {
  std::string s = "<mujoco model=\"bennett-linkage\">\n";
  s += "  <!-- screwmesh: the Bennett linkage, metres and kilograms, +Z up; the build pose is qpos0. -->\n";
  s += "  <compiler angle=\"radian\" meshdir=\".\" inertiafromgeom=\"false\"/>\n";
  // Newton to a tight tolerance and filterparent off: neighbours in the chain collide too (their
  // coaxial pieces are kept apart by contact bits instead).
  s += "  <option timestep=\"" + num(m.timestep_s) + "\" gravity=\"0 0 -9.81\" solver=\"Newton\" iterations=\"100\" "
       "tolerance=\"1e-12\">\n    <flag filterparent=\"disable\"/>\n  </option>\n";
  s += "  <visual>\n    <global offwidth=\"1280\" offheight=\"960\"/>\n  </visual>\n";
  s += "  <default>\n";
  s += "    <joint damping=\"" + num(m.damping_nms) + "\" frictionloss=\"" + num(m.friction_nm) + "\" limited=\"false\"/>\n";
  s += "    <default class=\"visual\">\n      <geom type=\"mesh\" contype=\"0\" conaffinity=\"0\" group=\"0\"/>\n    </default>\n";
  s += "    <default class=\"piece\">\n      <geom group=\"3\" rgba=\"0.9 0.3 0.2 0.4\"/>\n    </default>\n";
  s += "  </default>\n  <asset>\n";
  for (const MjcfLink& l : m.links)
    s += "    <mesh name=\"" + l.part.name + "\" file=\"" + file_name(l.part.name, MeshFormat::stl_binary) +
         "\" scale=\"0.001 0.001 0.001\"/>\n";
  return s + "  </asset>\n";
}

}  // namespace

std::string mjcf_text(const MjcfLinkage& m) {
  std::string s = header(m);
  s += "  <worldbody>\n    <light directional=\"true\" pos=\"0 0 1\" dir=\"0 0 -1\"/>\n";
  // Link 4, the ground: a body with no joint is fixed to the world.
  s += "    <body name=\"" + m.links[3].part.name + "\">\n" + link_body_contents(m.links[3], "      ") + "    </body>\n";
  std::string pad = "    ";
  for (int k = 0; k < 3; ++k) {
    s += pad + "<body name=\"" + m.links[k].part.name + "\">\n";
    pad += "  ";
    s += hinge(m, k, pad) + link_body_contents(m.links[k], pad);
  }
  for (int k = 2; k >= 0; --k) {
    pad.resize(pad.size() - 2);
    s += pad + "</body>\n";
  }
  s += "  </worldbody>\n";
  // Joint 4: link 3 held to link 4 at the joint's centre; a ball there suffices, the loop's
  // geometry turns it about the axis (the Bennett motion is the chain's only one). Stiff: the
  // fastest time constant the step allows, impedance near 1.
  s += "  <equality>\n    <connect name=\"loop\" body1=\"" + m.links[2].part.name + "\" body2=\"" + m.links[3].part.name +
       "\" anchor=\"" + vec(m.joint_centre[3], kMetresPerMm) + "\" solref=\"" + num(2.0 * m.timestep_s) +
       " 1\" solimp=\"0.9999 0.9999 0.001\"/>\n  </equality>\n";
  s += "  <actuator>\n    <position name=\"drive\" joint=\"joint-1\" kp=\"" + num(m.drive_kp_nm) + "\"/>\n  </actuator>\n";
  return s + "</mujoco>\n";
}

MjcfFiles write_mjcf(const MjcfLinkage& m, const std::filesystem::path& dir, core::AtomicOutput& out) {
  const std::string text = mjcf_text(m);  // refuses before any file is staged
  MjcfFiles files;
  for (const MjcfLink& l : m.links) {
    const std::filesystem::path path = dir / file_name(l.part.name, MeshFormat::stl_binary);
    files.meshes.push_back({path, l.part.name, MeshFormat::stl_binary,
                            write_mesh(std::span<const core::Part>(&l.part, 1), path, MeshFormat::stl_binary, out)});
  }
  files.xml = dir / "linkage.xml";
  const std::filesystem::path tmp = out.temporary_for(files.xml);
  std::ofstream f(tmp, std::ios::binary);
  f << text;
  f.close();
  if (!f) throw core::OutputError(files.xml.string() + ": cannot be written");
  return files;
}

}  // namespace screwmesh::export_
