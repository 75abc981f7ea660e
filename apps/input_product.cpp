// The product and its cell read by rank 0 alone (apps/inputs.hpp). The bytes broadcast are the
// loaded structures field by field, doubles by their bits (parallel/bytes.hpp): a decoded
// assembly or cell is exactly the one rank 0 loaded, whatever the file format behind it.
#include "apps/inputs.hpp"
#include "geometry/errors.hpp"
#include "geometry/load.hpp"
#include "geometry/units.hpp"
#include "motion/cell.hpp"
#include "parallel/bytes.hpp"
#include "parallel/jobs.hpp"
#include "relations/relation_set.hpp"

namespace asmplan::cli {

namespace {

using parallel::ByteReader;
using parallel::ByteWriter;

void write_box(ByteWriter& out, const Eigen::AlignedBox3d& box) {
  out.dense(box.min());
  out.dense(box.max());
}

void read_box(ByteReader& in, Eigen::AlignedBox3d& box) {
  in.dense(box.min());
  in.dense(box.max());
}

void write_surfaces(ByteWriter& out, const std::vector<geometry::AnalyticSurface>& surfaces) {
  out.u64(surfaces.size());
  for (const geometry::AnalyticSurface& s : surfaces) {
    out.u64(static_cast<std::uint64_t>(s.type));
    out.dense(s.point);
    out.dense(s.direction);
    out.f64(s.radius);
    out.f64(s.half_angle);
    out.u64(s.convex ? 1 : 0);
    out.i64(s.face);
  }
}

std::vector<geometry::AnalyticSurface> read_surfaces(ByteReader& in) {
  std::vector<geometry::AnalyticSurface> surfaces(in.u64());
  for (geometry::AnalyticSurface& s : surfaces) {
    s.type = static_cast<geometry::AnalyticSurface::Type>(in.u64());
    in.dense(s.point);
    in.dense(s.direction);
    s.radius = in.f64();
    s.half_angle = in.f64();
    s.convex = in.u64() != 0;
    s.face = static_cast<int>(in.i64());
  }
  return surfaces;
}

void write_mesh(ByteWriter& out, const geometry::Mesh& mesh) {
  out.u64(mesh.vertices.size());
  for (const Eigen::Vector3d& v : mesh.vertices) out.dense(v);
  out.u64(mesh.triangles.size());
  for (const std::array<int, 3>& t : mesh.triangles)
    for (const int corner : t) out.i64(corner);
}

geometry::Mesh read_mesh(ByteReader& in) {
  geometry::Mesh mesh;
  mesh.vertices.resize(in.u64());
  for (Eigen::Vector3d& v : mesh.vertices) in.dense(v);
  mesh.triangles.resize(in.u64());
  for (std::array<int, 3>& t : mesh.triangles)
    for (int& corner : t) corner = static_cast<int>(in.i64());
  return mesh;
}

void write_part(ByteWriter& out, const geometry::Part& part) {
  out.text(part.name);
  out.u64(static_cast<std::uint64_t>(part.label));
  out.text(part.label_reason);
  out.u64(part.is_base ? 1 : 0);
  write_mesh(out, part.mesh);
  out.f64(part.mass.volume);
  out.dense(part.mass.center_of_mass);
  out.dense(part.mass.inertia);
  write_box(out, part.bbox);
  out.text(part.source);
  write_surfaces(out, part.surfaces);
  out.ints(part.triangle_surface);
}

geometry::Part read_part(ByteReader& in) {
  geometry::Part part;
  part.name = in.text();
  part.label = static_cast<geometry::TaskLabel>(in.u64());
  part.label_reason = in.text();
  part.is_base = in.u64() != 0;
  part.mesh = read_mesh(in);
  part.mass.volume = in.f64();
  in.dense(part.mass.center_of_mass);
  in.dense(part.mass.inertia);
  read_box(in, part.bbox);
  part.source = in.text();
  part.surfaces = read_surfaces(in);
  part.triangle_surface = in.ints<int>();
  return part;
}

std::string encode_assembly(const geometry::Assembly& assembly) {
  ByteWriter out;
  out.u64(assembly.parts.size());
  for (const geometry::Part& part : assembly.parts) write_part(out, part);
  out.text(assembly.source_unit);
  out.text(assembly.source);
  out.u64(assembly.findings.size());
  for (const geometry::Finding& f : assembly.findings) {
    out.text(f.part);
    out.text(f.kind);
    out.text(f.message);
  }
  return std::move(out).bytes();
}

geometry::Assembly decode_assembly(const std::string& bytes) {
  ByteReader in(bytes);
  geometry::Assembly assembly;
  assembly.parts.resize(in.u64());
  for (geometry::Part& part : assembly.parts) part = read_part(in);
  assembly.source_unit = in.text();
  assembly.source = in.text();
  assembly.findings.resize(in.u64());
  for (geometry::Finding& f : assembly.findings) {
    f.part = in.text();
    f.kind = in.text();
    f.message = in.text();
  }
  return assembly;
}

void write_arm(ByteWriter& out, const motion::ArmDescription& arm) {
  out.u64(static_cast<std::uint64_t>(arm.model));
  out.u64(arm.dh.size());
  for (const motion::DhRow& row : arm.dh) {
    for (const double v : {row.a, row.alpha, row.d, row.theta}) out.f64(v);
    out.u64(static_cast<std::uint64_t>(row.type));
    out.f64(row.lower);
    out.f64(row.upper);
  }
  out.f64(arm.flange_d);
  out.text(arm.urdf.string());
  out.text(arm.urdf_xml);
  out.text(arm.base_link);
  out.text(arm.tip_link);
  out.dense(arm.T_W_B.matrix());
  out.dense(arm.T_F_T.matrix());
}

motion::ArmDescription read_arm(ByteReader& in) {
  motion::ArmDescription arm;
  arm.model = static_cast<motion::ArmDescription::Model>(in.u64());
  arm.dh.resize(in.u64());
  for (motion::DhRow& row : arm.dh) {
    for (double* v : {&row.a, &row.alpha, &row.d, &row.theta}) *v = in.f64();
    row.type = static_cast<motion::JointType>(in.u64());
    row.lower = in.f64();
    row.upper = in.f64();
  }
  arm.flange_d = in.f64();
  arm.urdf = in.text();
  arm.urdf_xml = in.text();
  arm.base_link = in.text();
  arm.tip_link = in.text();
  in.dense(arm.T_W_B.matrix());
  in.dense(arm.T_F_T.matrix());
  return arm;
}

std::string encode_cell(const motion::Cell& cell) {
  ByteWriter out;
  out.dense(cell.table.size);
  out.dense(cell.table.centre);
  out.dense(cell.fixture.size);
  out.dense(cell.fixture.T_WX.matrix());
  out.u64(cell.trays.size());
  for (const motion::Tray& tray : cell.trays) {
    out.text(tray.name);
    out.dense(tray.T_WT.matrix());
    out.dense(tray.pocket);
    out.f64(tray.wall);
    out.f64(tray.floor);
    out.u64(tray.parts.size());
    for (const motion::TrayPart& p : tray.parts) {
      out.text(p.part);
      out.dense(p.T_TA.matrix());
    }
  }
  const motion::GripperSpec& g = cell.gripper;
  for (const double v : {g.stroke, g.finger_width, g.finger_thickness, g.finger_length, g.pad_length}) out.f64(v);
  out.dense(g.palm);
  const motion::ScrewdriverSpec& s = cell.screwdriver;
  for (const double v : {s.bit_radius, s.bit_length, s.body_radius, s.body_length}) out.f64(v);
  write_arm(out, cell.arm);
  return std::move(out).bytes();
}

motion::Cell decode_cell(const std::string& bytes) {
  ByteReader in(bytes);
  motion::Cell cell;
  in.dense(cell.table.size);
  in.dense(cell.table.centre);
  in.dense(cell.fixture.size);
  in.dense(cell.fixture.T_WX.matrix());
  cell.trays.resize(in.u64());
  for (motion::Tray& tray : cell.trays) {
    tray.name = in.text();
    in.dense(tray.T_WT.matrix());
    in.dense(tray.pocket);
    tray.wall = in.f64();
    tray.floor = in.f64();
    tray.parts.resize(in.u64());
    for (motion::TrayPart& p : tray.parts) {
      p.part = in.text();
      in.dense(p.T_TA.matrix());
    }
  }
  motion::GripperSpec& g = cell.gripper;
  for (double* v : {&g.stroke, &g.finger_width, &g.finger_thickness, &g.finger_length, &g.pad_length}) *v = in.f64();
  in.dense(g.palm);
  motion::ScrewdriverSpec& s = cell.screwdriver;
  for (double* v : {&s.bit_radius, &s.bit_length, &s.body_radius, &s.body_length}) *v = in.f64();
  cell.arm = read_arm(in);
  return cell;
}

}  // namespace

geometry::Assembly load_assembly_on_root(const std::filesystem::path& input, const geometry::LoadOptions& options) {
  return decode_assembly(parallel::from_root([&] { return encode_assembly(geometry::load_assembly(input, options)); }));
}

motion::Cell cell_on_root(const std::string& file, const geometry::Assembly& assembly, const relations::RelationSet& relations) {
  if (file.empty()) return motion::default_cell(assembly, relations);
  return decode_cell(parallel::from_root([&] { return encode_cell(motion::read_cell(file, assembly)); }));
}

double motion_eps_c(const relations::RelationSet& relations, const std::string& what) {
  const auto mm = geometry::millimetres_per_unit(relations.unit);
  if (!mm) throw InputError(what + ": unknown unit '" + relations.unit + "'");
  return relations.tolerance * *mm;
}

}  // namespace asmplan::cli
