// screwmesh cylindroid, input {"screws": [screw, screw]}: the 2-system of two screws (Perez Gracia
// ch. 3), its principal axes and principal frame.
#include <cmath>

#include "screwmesh/core/angle_units.h"
#include "screwmesh/spec/read_task.h"
#include "screwmesh/spec/cylindroid_json.h"
#include "screwmesh/geom/two_screw_cylindroid.h"

namespace screwmesh::spec {

namespace {
constexpr int kMaxSamples = 100000;

int read_samples(const json& in) {
  if (!in.contains("samples")) return 0;
  const json& j = in["samples"];
  if (!j.is_number_integer() || j.get<long long>() < 1 || j.get<long long>() > kMaxSamples)
    throw core::InputError("samples", "expected an integer from 1 to " + std::to_string(kMaxSamples));
  return j.get<int>();
}
}  // namespace

json compute_cylindroid_of_screws(const json& in) {
  check_keys(in, "", {"screws", "samples"});
  const pipeline::ScrewsTask t = read_screws(in["screws"], "screws");
  const auto c = geom::TwoScrewCylindroid::from_screws(t.screws[0], t.screws[1]);  // names screws[i] itself
  return two_screw_cylindroid_json(c, read_samples(in));
}

json two_screw_cylindroid_json(const geom::TwoScrewCylindroid& c, int samples) {
  json out;
  out["kind"] = c.kind == geom::CylindroidKind::pencil ? "pencil" : "cylindroid";
  out["nodal_line"] = {{"point", to_json(c.centre())}, {"direction", to_json(c.nodal_direction())}};
  out["principal_axes"] = json::array({to_json(c.max_pitch_axis()), to_json(c.min_pitch_axis())});
  out["pitch_max"] = c.pitch_max;
  out["pitch_min"] = c.pitch_min;
  out["ends"] = json::array({to_json(c.ends()[0]), to_json(c.ends()[1])});
  out["sigma_deg"] = c.sigma * core::kDegreesPerRadian;
  out["z0"] = c.z0;
  out["principal_frame"] = to_json(c.principal_frame);
  out["delta_deg"] = c.delta * core::kDegreesPerRadian;
  out["d"] = c.d;
  out["feet"] = json::array({to_json(c.foot_a), to_json(c.foot_b)});
  if (c.kind == geom::CylindroidKind::pencil)
    out["note"] = "equal pitches on intersecting axes: a plane pencil; principal axes chosen along screws[0]";
  if (samples > 0) {
    // from the minimum-pitch axis through half a turn; theta_deg is measured from screws[0]
    json gens = json::array();
    for (int k = 0; k < samples; ++k) {
      const double theta = 0.5 * c.sigma + M_PI * k / samples;
      json g = to_json(c.generator(theta));
      g["theta_deg"] = theta * core::kDegreesPerRadian;
      gens.push_back(std::move(g));
    }
    out["generators"] = std::move(gens);
  }
  return out;
}

}  // namespace screwmesh::spec
