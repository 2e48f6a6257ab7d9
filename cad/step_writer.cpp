#include "screwmesh/cad/step_writer.h"

#include <mutex>
#include <string>
#include <vector>

#include <APIHeaderSection_MakeHeader.hxx>
#include <BRepGProp.hxx>
#include <BRep_Builder.hxx>
#include <GProp_GProps.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <STEPControl_Writer.hxx>
#include <StepData_StepModel.hxx>
#include <StepBasic_Product.hxx>
#include <StepShape_ManifoldSolidBrep.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TopoDS_Compound.hxx>

#include "exact_shape.h"
#include "screwmesh/core/error.h"

namespace screwmesh::cad {
namespace {

// OCCT's writer settings (Interface_Static) and its messenger are process-wide.
std::mutex& writer_mutex() {
  static std::mutex m;
  return m;
}

Handle(TCollection_HAsciiString) text(const std::string& s) { return new TCollection_HAsciiString(s.c_str()); }

// The settings every file is written with: AP214, millimetres; and OCCT's console printer
// removed, so that the writer's statistics do not reach the run's stdout. After a writer exists:
// the first one declares the settings.
void configure() {
  Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
  Interface_Static::SetCVal("write.step.schema", "AP214IS");
  Interface_Static::SetCVal("write.step.unit", "MM");
}

// Every entity of type T in the model, in the order the writer made them.
template <class T>
std::vector<Handle(T)> entities(const Handle(StepData_StepModel)& model) {
  std::vector<Handle(T)> out;
  for (Standard_Integer e = 1; e <= model->NbEntities(); ++e)
    if (const Handle(T) t = Handle(T)::DownCast(model->Value(e)); !t.IsNull()) out.push_back(t);
  return out;
}

// Names the writer's PRODUCTs and MANIFOLD_SOLID_BREPs after the parts (its own names carry a
// counter of the process's files: other bytes for the same solids). A compound is written as an
// assembly: its product first, then one product per solid. The writer translates a compound's
// solids in their order and adds each one's entities as it makes them, so the k-th solid's are
// the k-th in the model.
void name_parts(STEPControl_Writer& w, std::span<const StepSolid> solids, const std::string& product,
                const std::filesystem::path& path) {
  const auto breps = entities<StepShape_ManifoldSolidBrep>(w.Model());
  const auto products = entities<StepBasic_Product>(w.Model());
  const std::size_t n = solids.size();
  if (breps.size() != n || products.size() != (n == 1 ? 1 : n + 1))
    throw core::Error(core::ErrorKind::internal, path.string() + ": the STEP writer made " + std::to_string(breps.size()) + " solids of " + std::to_string(n));
  const auto name = [](const Handle(StepBasic_Product)& p, const std::string& s) {
    p->SetId(text(s));
    p->SetName(text(s));
  };
  name(products.front(), product);
  for (std::size_t k = 0; k < n; ++k) {
    breps[k]->SetName(text(solids[k].name));
    if (n > 1) name(products[k + 1], solids[k].name);
  }
}

// The header of the file: its name, and a fixed time stamp, author and system instead of the
// writer's clock and user, so that the same solids write the same bytes.
void fix_header(STEPControl_Writer& w, const std::filesystem::path& path) {
  APIHeaderSection_MakeHeader h(w.Model());
  h.SetName(text(path.filename().string()));
  h.SetTimeStamp(text("2000-01-01T00:00:00"));
  h.SetAuthorValue(1, text("screwmesh"));
  h.SetOrganizationValue(1, text("screwmesh"));
  h.SetOriginatingSystem(text("screwmesh with OpenCASCADE 7.6"));
  h.SetPreprocessorVersion(text("OpenCASCADE 7.6"));
  h.SetAuthorisation(text(""));
}

}  // namespace

void write_step(std::span<const StepSolid> solids, const std::string& product, const std::filesystem::path& path,
                core::AtomicOutput& out) {
  std::vector<TopoDS_Solid> shapes;
  for (const StepSolid& s : solids) shapes.push_back(exact_shape(s));
  BRep_Builder builder;
  TopoDS_Compound compound;
  builder.MakeCompound(compound);
  for (const TopoDS_Solid& s : shapes) builder.Add(compound, s);

  const std::lock_guard lock(writer_mutex());
  STEPControl_Writer w;
  configure();
  const TopoDS_Shape root = shapes.size() == 1 ? TopoDS_Shape(shapes.front()) : TopoDS_Shape(compound);
  if (w.Transfer(root, STEPControl_ManifoldSolidBrep) != IFSelect_RetDone)
    throw core::Error(core::ErrorKind::internal, path.string() + ": OpenCASCADE could not translate the solids to STEP");
  name_parts(w, solids, product, path);
  fix_header(w, path);
  if (w.Write(out.temporary_for(path).c_str()) != IFSelect_RetDone) throw core::OutputError(path.string() + ": cannot write");
}

double exact_volume(const StepSolid& solid) {
  GProp_GProps props;
  BRepGProp::VolumeProperties(exact_shape(solid), props);
  return props.Mass();
}

}  // namespace screwmesh::cad
