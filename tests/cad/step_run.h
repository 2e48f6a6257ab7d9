#pragma once
// The default sample's solids that STEP writes in STL and STEP, run once for the suite (twice, for
// the same-bytes check), and OCCT's reading of a STEP file (of a run's, or of solids written).
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <STEPControl_Reader.hxx>
#include <TopoDS_Shape.hxx>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "screwmesh/cad/step_writer.h"

namespace screwmesh::test {

// The default sample (samples/default.json) with only the solids STEP writes, in STL and STEP,
// its meshes fine.
inline std::string step_spec() {
  std::ifstream in(std::string(SCREWMESH_SOURCE_DIR) + "/samples/default.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["solids"] = {"links", "assembly", "tetrahedron", "clearance-coupon", "print", "kit"};
  j["formats"] = {"stl", "step"};
  j["figures"] = nlohmann::json::array();
  j["kit_allow_support"] = true;  // the kit needs support today (README): its STEP is checked all the same
  // At the default 0.05 mm the bars' inscribed polygons (13 sides) hold 3 % less than the circle:
  // 0.004 mm brings every mesh within 0.2 % of its exact solid, under the 0.5 % the check allows.
  j["chordal_error_mm"] = 0.004;
  return j.dump();
}

// A file's bytes ("" when it cannot be read).
inline std::string slurp_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Runs `screwmesh run SPEC --out DIR` into a fresh DIR under the temporary folder; returns the exit code.
inline int run_into(const std::filesystem::path& dir, const std::string& spec, std::string* err = nullptr) {
  std::filesystem::remove_all(dir);
  const std::filesystem::path spec_file = dir.string() + ".json", err_file = dir.string() + ".err";
  std::ofstream(spec_file) << spec;
  const std::string cmd = std::string(SCREWMESH_EXE) + " run " + spec_file.string() + " --out " + dir.string() +
                          " > /dev/null 2> " + err_file.string();
  const int status = std::system(cmd.c_str());
  if (err) *err = slurp_file(err_file);
  std::filesystem::remove(spec_file);
  std::filesystem::remove(err_file);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The shape OCCT's STEP reader makes of a file (null when it cannot read it).
inline TopoDS_Shape read_step(const std::filesystem::path& path) {
  STEPControl_Reader reader;
  if (reader.ReadFile(path.c_str()) != IFSelect_RetDone) return {};
  reader.TransferRoots();
  return reader.OneShape();
}

// A STEP file of the solids written to the temporary folder and read back: OCCT's shape of it
// and its bytes.
struct Written {
  TopoDS_Shape shape;
  std::string bytes;
};
inline Written write_and_read(const std::vector<cad::StepSolid>& solids, const std::string& stem) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / (stem + "-" + std::to_string(::getpid()) + ".step");
  {
    core::AtomicOutput out;
    cad::write_step(solids, stem, path, out);
    out.commit();
  }
  Written w{read_step(path), slurp_file(path)};
  std::filesystem::remove(path);
  return w;
}

}  // namespace screwmesh::test
