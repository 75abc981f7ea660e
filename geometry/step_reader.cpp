// STEP assemblies through OpenCASCADE's XCAF reader (see step_reader.hpp). The file's frame and
// unit are checked here, the assembly tree walked, every prototype tessellated once; the per-face
// work is in step_faces.cpp.
#include "geometry/step_reader.hpp"

#include <BRepBndLib.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <STEPConstruct_UnitContext.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <StepBasic_ConversionBasedUnit.hxx>
#include <STEPConstruct_Tool.hxx>
#include <StepData_StepModel.hxx>
#include <StepRepr_NextAssemblyUsageOccurrence.hxx>
#include <StepGeom_GeomRepContextAndGlobUnitAssCtxAndGlobUncertaintyAssCtx.hxx>
#include <StepGeom_GeometricRepresentationContextAndGlobalUnitAssignedContext.hxx>
#include <StepRepr_GlobalUnitAssignedContext.hxx>
#include <TCollection_AsciiString.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDF_Tool.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <numbers>

#include "geometry/errors.hpp"
#include "geometry/json_fields.hpp"
#include "geometry/step_faces.hpp"
#include "geometry/surface_transform.hpp"
#include "geometry/units.hpp"

namespace asmplan::geometry {

namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) { throw MeshError(file.string() + ": " + what); }

/// OCCT prints transfer statistics and warnings on stdout; asmplan reports through its own errors.
void silence_occt() {
  static std::once_flag once;
  std::call_once(once, [] { Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream)); });
}

std::string trimmed(std::string text) {
  const auto blank = [](unsigned char c) { return std::isspace(c) != 0; };
  text.erase(text.begin(), std::find_if_not(text.begin(), text.end(), blank));
  text.erase(std::find_if_not(text.rbegin(), text.rend(), blank).base(), text.end());
  return text;
}

/// What OCCT would only report vaguely or not at all: a missing or empty file, one that is not
/// ISO 10303-21 at all, and one cut off before its trailer (OCCT parses a truncated file as far
/// as it goes and returns the fragment without complaint).
void check_frame(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) fail(file, "no such file");
  if (!std::filesystem::is_regular_file(file, ec)) fail(file, "not a regular file");
  const auto size = std::filesystem::file_size(file, ec);
  if (ec || size == 0) fail(file, "empty file");
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file, "cannot open for reading");
  constexpr std::streamoff kWindow = 4096;
  std::string head(static_cast<std::size_t>(std::min<std::streamoff>(kWindow, static_cast<std::streamoff>(size))), '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  if (!trimmed(head).starts_with("ISO-10303-21;")) fail(file, "not a STEP file (it does not begin with ISO-10303-21;)");
  const std::streamoff tail_size = std::min<std::streamoff>(kWindow, static_cast<std::streamoff>(size));
  std::string tail(static_cast<std::size_t>(tail_size), '\0');
  in.seekg(static_cast<std::streamoff>(size) - tail_size);
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  if (!trimmed(tail).ends_with("END-ISO-10303-21;")) fail(file, "truncated STEP file (it does not end with END-ISO-10303-21;)");
}

/// Entities OCCT could not parse: a damaged file whose geometry would be silently incomplete.
void check_entities(const std::filesystem::path& file, const Handle(StepData_StepModel)& model) {
  int bad = 0, first = 0;
  for (int i = 1; i <= model->NbEntities(); ++i)
    if (model->IsErrorEntity(i) && bad++ == 0) first = model->IdentLabel(model->Value(i));
  if (bad > 0)
    fail(file, "STEP syntax error in entity #" + std::to_string(first) + (bad > 1 ? " and " + std::to_string(bad - 1) + " more" : ""));
}

Handle(StepRepr_GlobalUnitAssignedContext) unit_context(const Handle(Standard_Transient)& entity) {
  if (const auto a = Handle(StepGeom_GeometricRepresentationContextAndGlobalUnitAssignedContext)::DownCast(entity))
    return a->GlobalUnitAssignedContext();
  if (const auto b = Handle(StepGeom_GeomRepContextAndGlobUnitAssCtxAndGlobUncertaintyAssCtx)::DownCast(entity))
    return b->GlobalUnitAssignedContext();
  return {};
}

/// The name a context gives its length unit, for messages: a conversion-based unit's own name.
std::string length_unit_name(const Handle(StepRepr_GlobalUnitAssignedContext)& context) {
  for (int i = 1; i <= context->NbUnits(); ++i)
    if (const auto unit = Handle(StepBasic_ConversionBasedUnit)::DownCast(context->UnitsValue(i)); unit && !unit->Name().IsNull())
      if (STEPConstruct_UnitContext probe; probe.ComputeFactors(unit) == 0 && probe.LengthDone()) {
        std::string quoted(1, '\'');  // built piecewise: GCC 12 reports a false -Wrestrict on "'" + string
        quoted += unit->Name()->ToCString();
        return quoted + "' ";
      }
  return "";
}

/// Millimetres per unit of the file's numbers, and the asmplan name of that unit ("" when it is
/// none of m, cm, mm, in): the length unit of the first representation context. OCCT converts
/// every context by its own unit; the first one names the file's unit.
struct FileUnit {
  double mm = 1.0;
  std::string name;
  std::string description;  ///< for messages: "'FOOT' (304.8 mm)"
  bool declared = false;
};

FileUnit file_unit(const std::filesystem::path& file, const Handle(StepData_StepModel)& model) {
  FileUnit unit;
  for (int i = 1; i <= model->NbEntities() && !unit.declared; ++i) {
    const Handle(StepRepr_GlobalUnitAssignedContext) context = unit_context(model->Value(i));
    if (context.IsNull()) continue;
    STEPConstruct_UnitContext factors;
    factors.ComputeFactors(context);
    if (!factors.LengthDone())
      fail(file, "unknown length unit (representation context #" + std::to_string(model->IdentLabel(model->Value(i))) +
                     " has none OpenCASCADE can evaluate)");
    unit = {factors.LengthFactor(), "", length_unit_name(context) + "(" + shortest(factors.LengthFactor()) + " mm)", true};
  }
  for (const std::string name : {"m", "cm", "mm", "in"})
    if (std::abs(*millimetres_per_unit(name) / unit.mm - 1.0) < 1e-9) unit.name = name;
  return unit;
}

std::string label_name(const TDF_Label& label) {
  Handle(TDataStd_Name) name;
  if (!label.FindAttribute(TDataStd_Name::GetID(), name)) return "";
  return trimmed(TCollection_AsciiString(name->Get(), '?').ToCString());
}

/// Names exporters give instances when the user gave none: OCCT's label entries ("=>[0:1:1:3]")
/// and NEXT_ASSEMBLY_USAGE_OCCURRENCE numbers ("NAUO12").
bool is_placeholder(const std::string& name) {
  if (name.empty() || name.starts_with("=>")) return true;
  return name.starts_with("NAUO") && std::all_of(name.begin() + 4, name.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

std::string entry_of(const TDF_Label& label) {
  TCollection_AsciiString entry;
  TDF_Tool::Entry(label, entry);
  return entry.ToCString();
}

/// The instance names the file gives, by component label: the `name` of each
/// NEXT_ASSEMBLY_USAGE_OCCURRENCE (XCAF names an unnamed instance by the occurrence's `id`
/// instead, a number, which is no name). Placeholders are left out.
std::map<std::string, std::string> instance_names(STEPCAFControl_Reader& reader, const Handle(XCAFDoc_ShapeTool)& shapes) {
  std::map<std::string, std::string> names;
  const STEPConstruct_Tool tool(reader.ChangeReader().WS());
  const Handle(StepData_StepModel) model = reader.ChangeReader().StepModel();
  for (int i = 1; i <= model->NbEntities(); ++i) {
    const auto nauo = Handle(StepRepr_NextAssemblyUsageOccurrence)::DownCast(model->Value(i));
    if (nauo.IsNull() || nauo->Name().IsNull()) continue;
    const TDF_Label component = STEPCAFControl_Reader::FindInstance(nauo, shapes, tool, reader.GetShapeLabelMap());
    const std::string name = trimmed(nauo->Name()->ToCString());
    if (!component.IsNull() && !is_placeholder(name)) names[entry_of(component)] = name;
  }
  return names;
}

/// A leaf of the assembly tree: the prototype shape's label, its placement composed from the root, its name.
struct Leaf {
  TDF_Label prototype;
  TopLoc_Location placement;
  std::string name;
};

/// A malformed file can make the tree cyclic; real products nest a handful of levels.
constexpr int kMaxAssemblyDepth = 64;

/// What the walk of the assembly tree carries along.
struct Walk {
  const std::filesystem::path& file;
  const std::map<std::string, std::string>& instance_names;
  std::vector<Leaf>& leaves;
};

void collect_leaves(const Walk& walk, const TDF_Label& shape, const TopLoc_Location& placement, const std::string& name, int depth) {
  if (depth > kMaxAssemblyDepth)
    fail(walk.file, "assembly nested deeper than " + std::to_string(kMaxAssemblyDepth) + " levels (a cycle?)");
  if (!XCAFDoc_ShapeTool::IsAssembly(shape)) {
    walk.leaves.push_back({shape, placement, name});
    return;
  }
  TDF_LabelSequence components;
  XCAFDoc_ShapeTool::GetComponents(shape, components);
  for (int i = 1; i <= components.Length(); ++i) {
    TDF_Label prototype;
    if (!XCAFDoc_ShapeTool::GetReferredShape(components.Value(i), prototype)) continue;
    const auto instance = walk.instance_names.find(entry_of(components.Value(i)));
    collect_leaves(walk, prototype, placement * XCAFDoc_ShapeTool::GetLocation(components.Value(i)),
                   instance != walk.instance_names.end() ? instance->second : label_name(prototype), depth + 1);
  }
}

std::vector<TopoDS_Shape> solids_of(const TopoDS_Shape& shape) {
  std::vector<TopoDS_Shape> solids;
  for (TopExp_Explorer e(shape, TopAbs_SOLID); e.More(); e.Next()) solids.push_back(e.Current());
  return solids;
}

int face_count(const TopoDS_Shape& shape) {
  int n = 0;
  for (TopExp_Explorer e(shape, TopAbs_FACE); e.More(); e.Next()) ++n;
  return n;
}

double diagonal(const TopoDS_Shape& shape) {
  Bnd_Box box;
  BRepBndLib::Add(shape, box, Standard_False);
  return box.IsVoid() ? 0.0 : std::sqrt(box.SquareExtent());
}

/// Face tolerances are the exporter's own accuracy claim; the analytic test never asks for better.
double analytic_tolerance(const TopoDS_Shape& solid) {
  double tolerance = kRelativeAnalyticTolerance * diagonal(solid);
  for (TopExp_Explorer e(solid, TopAbs_FACE); e.More(); e.Next()) tolerance = std::max(tolerance, BRep_Tool::Tolerance(TopoDS::Face(e.Current())));
  return tolerance;
}

/// The placement as a matrix (mm). STEP places instances by pairs of right-handed axis placements,
/// so it is a rigid motion (OCCT cannot even write a mirrored or scaled instance).
Eigen::Isometry3d placement_matrix(const Leaf& leaf) {
  const gp_Trsf& t = leaf.placement.Transformation();
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) m.matrix()(r, c) = t.Value(r + 1, c + 1);
  return m;
}

/// A prototype solid moved to its instance and expressed in the file's numbers (mm / file_mm).
StepPart instance_part(const step_detail::SolidMesh& solid, const Eigen::Isometry3d& placement, double file_mm, const std::string& name) {
  StepPart part;
  part.name = name;
  part.untriangulated_faces = solid.untriangulated_faces;
  part.mesh.vertices.reserve(solid.mesh.vertices.size());
  for (const auto& v : solid.mesh.vertices) part.mesh.vertices.push_back(placement * v / file_mm);
  part.mesh.triangles = solid.mesh.triangles;
  for (const auto& s : solid.surfaces) part.surfaces.push_back(scaled(transformed(s, placement), 1.0 / file_mm));
  part.triangle_surface = solid.triangle_surface;
  return part;
}

void check_deflection(const Deflection& d) {
  if (!std::isfinite(d.value) || d.value <= 0.0)
    throw InputError("deflection must be a positive number, not " + shortest(d.value));
}

/// The XCAF document and what the walk needs from it, kept alive together.
class StepDocument {
 public:
  StepDocument() { XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", doc_); }
  ~StepDocument() { XCAFApp_Application::GetApplication()->Close(doc_); }
  StepDocument(const StepDocument&) = delete;
  StepDocument& operator=(const StepDocument&) = delete;
  Handle(TDocStd_Document)& doc() { return doc_; }

 private:
  Handle(TDocStd_Document) doc_;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

StepAssembly read_locked(const std::filesystem::path& file, const StepReadOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  check_deflection(options.deflection);
  check_frame(file);
  STEPCAFControl_Reader reader;
  reader.SetNameMode(Standard_True);
  if (reader.ReadFile(file.string().c_str()) != IFSelect_RetDone) fail(file, "OpenCASCADE cannot parse it as STEP");
  const Handle(StepData_StepModel) model = reader.ChangeReader().StepModel();
  check_entities(file, model);
  if (reader.NbRootsForTransfer() == 0) fail(file, "no shapes: the assembly is empty");
  const FileUnit unit = file_unit(file, model);
  StepAssembly assembly;
  if (options.unit) {
    assembly.unit = *options.unit;
  } else if (!unit.declared) {
    fail(file, "no length unit in the file; give the unit explicitly");
  } else if (unit.name.empty()) {
    fail(file, "length unit " + unit.description + " is not one of " + known_units() + "; give the unit explicitly");
  } else {
    assembly.unit = unit.name;
  }
  StepDocument document;
  if (!reader.Transfer(document.doc())) fail(file, "OpenCASCADE could not transfer its shapes");
  const Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(document.doc()->Main());
  TDF_LabelSequence roots;
  shapes->GetFreeShapes(roots);
  std::vector<Leaf> leaves;
  const std::map<std::string, std::string> names = instance_names(reader, shapes);
  const Walk walk{file, names, leaves};
  double file_diagonal = 0.0;
  for (int i = 1; i <= roots.Length(); ++i) {
    collect_leaves(walk, roots.Value(i), TopLoc_Location(), label_name(roots.Value(i)), 0);
    file_diagonal = std::max(file_diagonal, diagonal(XCAFDoc_ShapeTool::GetShape(roots.Value(i))));
  }
  if (leaves.empty()) fail(file, "no parts: the assembly is empty");
  assembly.seconds.read = seconds_since(start);
  const auto tessellation_start = std::chrono::steady_clock::now();
  // In OCCT's millimetres: a deflection in the input unit is one in the file's numbers.
  const double deflection = options.deflection.relative ? options.deflection.value * file_diagonal : options.deflection.value * unit.mm;
  if (deflection > kMaxRelativeDeflection * file_diagonal)
    fail(file, "deflection " + shortest(deflection / unit.mm) + " " + assembly.unit + " is over " + shortest(100 * kMaxRelativeDeflection) +
                   " % of the product's diagonal (" + shortest(file_diagonal / unit.mm) + "); contacts need chords far below it");
  // BRepMesh keeps neighbouring facets to about half its angular deflection (measured: 30 degrees
  // gives 24 facets on a full cylinder).
  const double angle = 2 * kStepFacetAngleDeg * std::numbers::pi / 180.0;
  std::map<std::string, std::vector<step_detail::SolidMesh>> prototypes;  // by label entry: each meshed once
  for (Leaf& leaf : leaves) {
    if (leaf.name.empty()) leaf.name = file.stem().string();
    const std::string entry = entry_of(leaf.prototype);
    auto it = prototypes.find(entry);
    if (it == prototypes.end()) {
      const TopoDS_Shape shape = XCAFDoc_ShapeTool::GetShape(leaf.prototype);
      const std::vector<TopoDS_Shape> solids = solids_of(shape);
      if (solids.empty())
        fail(file, "part '" + leaf.name + "' has no solid (" + std::to_string(face_count(shape)) +
                       " loose faces: a surface or wireframe model, not a closed part)");
      BRepMesh_IncrementalMesh(shape, deflection, Standard_False, angle, Standard_True);
      std::vector<step_detail::SolidMesh> meshes;
      for (const TopoDS_Shape& solid : solids) meshes.push_back(step_detail::solid_mesh(solid, analytic_tolerance(solid)));
      it = prototypes.emplace(entry, std::move(meshes)).first;
    }
    const Eigen::Isometry3d placement = placement_matrix(leaf);
    for (const auto& solid : it->second) assembly.parts.push_back(instance_part(solid, placement, unit.mm, leaf.name));
  }
  assembly.seconds.tessellation = seconds_since(tessellation_start);
  return assembly;
}

}  // namespace

StepAssembly read_step(const std::filesystem::path& file, const StepReadOptions& options) {
  static std::mutex occt_globals;
  const std::lock_guard lock(occt_globals);
  silence_occt();
  try {
    return read_locked(file, options);
  } catch (const Standard_Failure& e) {
    fail(file, std::string("OpenCASCADE failed: ") + e.GetMessageString());
  }
}

StepPart merged(std::vector<StepPart> parts, std::string name) {
  StepPart out;
  out.name = std::move(name);
  for (StepPart& part : parts) {
    const int vertex_offset = static_cast<int>(out.mesh.vertices.size());
    const int surface_offset = static_cast<int>(out.surfaces.size());
    out.mesh.vertices.insert(out.mesh.vertices.end(), part.mesh.vertices.begin(), part.mesh.vertices.end());
    for (const auto& t : part.mesh.triangles) out.mesh.triangles.push_back({t[0] + vertex_offset, t[1] + vertex_offset, t[2] + vertex_offset});
    for (AnalyticSurface s : part.surfaces) {
      s.face += surface_offset;
      out.surfaces.push_back(s);
    }
    for (int s : part.triangle_surface) out.triangle_surface.push_back(s + surface_offset);
    out.untriangulated_faces += part.untriangulated_faces;
  }
  return out;
}

bool is_step_file(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".step" || ext == ".stp" || ext == ".p21";
}

}  // namespace asmplan::geometry
