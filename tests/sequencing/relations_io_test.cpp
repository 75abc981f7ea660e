// relations.json reader/writer (issue 3 format), CSV, DOT and the PartGraph.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include <filesystem>
#include <fstream>

#include "relations/part_graph.hpp"
#include "relations/relations_io.hpp"
#include "seq_fixtures.hpp"

namespace asmplan::relations {
namespace {

using nlohmann::json;

/// The five-part fixture with every optional section filled.
RelationSet full_product() {
  RelationSet rs = sequencing::testing::small_product(true);
  rs.motion->uncertainty[4].assembly[0].transport = 0.5;
  rs.motion->reasons = {"", "", "", "", "picking failed with every grasp (first: pick: not solved by rrtconnect)"};
  rs.unit = "mm";
  rs.tolerance = 0.05;
  rs.method = DocMethod::kinematic;
  rs.frame = "world";
  rs.doc_kinematic = rs.doc;
  for (std::size_t j = 0; j < 12; ++j) rs.free_motion[j] = IntMatrix::Constant(5, 5, static_cast<int>(j % 2));
  Contact c;
  c.reference = 0;
  c.moving = 1;
  c.category = Category::cylinder;
  c.doc_table = 8;
  c.doc_kinematic = 7;
  c.area = 12.5;
  c.frame.origin = {1, 2, 3};
  c.frame.axes << 0, 1, 0, 0, 0, 1, 1, 0, 0;
  c.free_motion[4] = true;
  Patch plane;
  plane.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  plane.normal = {0, 0, 1};
  plane.area = 0.5;
  Patch cylinder;
  cylinder.kind = Patch::Kind::cylinder;
  cylinder.points = {{1, 0, 0}};
  cylinder.axis_point = {0, 0, -1};
  cylinder.axis = {0, 0, 1};
  cylinder.radius = 4;
  cylinder.axis_min = -1;
  cylinder.axis_max = 2;
  cylinder.moving_is_shaft = false;
  cylinder.angular_extent = 6.28;
  c.patches = {plane, cylinder};
  rs.contacts.push_back(c);
  rs.motion->feasible = IntMatrix::Ones(5, 5);
  rs.findings.push_back({"interference", "a and b overlap by 0.2 mm"});
  return rs;
}

/// The minimal hand-written form: parts and the three needed matrices.
json minimal_document() {
  return json::parse(R"({
    "parts": [
      {"name": "base", "label": "plate", "base": true, "centroid": [0, 0, 0]},
      {"name": "pin", "label": "graspable", "centroid": [0, 0, 10]},
      {"name": "screw", "label": "screw", "centroid": [5, 0, 10]}],
    "matrices": {
      "contact": [[0, 1, 1], [1, 0, 0], [1, 0, 0]],
      "free": [[0, 1, 1], [1, 0, 1], [1, 1, 0]],
      "doc": [[0, 8, 10], [8, 0, 0], [10, 0, 0]]}})");
}

/// The message of the RelationsFormatError `document` raises.
std::string error_of(const json& document) {
  try {
    relations_from_json(document, "in.json");
  } catch (const RelationsFormatError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RelationsIo, RoundTripKeepsEverything) {
  const RelationSet rs = full_product();
  const json doc = to_json(rs);
  EXPECT_EQ(doc["format"], "asmplan.relations");
  EXPECT_EQ(doc["version"], 3);
  EXPECT_EQ(doc["motions"].size(), 12U);
  const RelationSet back = relations_from_json(doc, "round-trip");
  ASSERT_EQ(back.size(), 5);
  EXPECT_EQ(back.parts[2].name, "b");
  EXPECT_EQ(back.parts[3].label, "screw");
  EXPECT_TRUE(back.parts[0].base);
  EXPECT_EQ(back.parts[4].centroid, Eigen::Vector3d(0, 0, 10));
  EXPECT_EQ(back.method, DocMethod::kinematic);
  EXPECT_EQ(back.frame, "world");
  EXPECT_DOUBLE_EQ(back.tolerance, 0.05);
  EXPECT_EQ(back.contact, rs.contact);
  EXPECT_EQ(back.free, rs.free);
  EXPECT_EQ(back.doc, rs.doc);
  EXPECT_EQ(back.doc_table, rs.doc_table);
  EXPECT_EQ(back.doc_kinematic, rs.doc_kinematic);
  for (std::size_t j = 0; j < 12; ++j) EXPECT_EQ(back.free_motion[j], rs.free_motion[j]);
  ASSERT_EQ(back.contacts.size(), 1U);
  const Contact& c = back.contacts[0];
  EXPECT_EQ(c.category, Category::cylinder);
  EXPECT_EQ(c.doc_kinematic, 7);
  EXPECT_EQ(c.frame.axes, rs.contacts[0].frame.axes);
  EXPECT_EQ(c.free_motion, rs.contacts[0].free_motion);
  ASSERT_EQ(c.patches.size(), 2U);
  EXPECT_EQ(c.patches[0].points, rs.contacts[0].patches[0].points);
  EXPECT_EQ(c.patches[1].kind, Patch::Kind::cylinder);
  EXPECT_FALSE(c.patches[1].moving_is_shaft);
  EXPECT_DOUBLE_EQ(c.patches[1].angular_extent, 6.28);
  ASSERT_EQ(back.removal.size(), 5U);
  EXPECT_EQ(back.removal[2].free_mask[0], std::vector<std::uint64_t>{0b01});
  EXPECT_EQ(back.removal[3].free_mask[4], std::vector<std::uint64_t>{0b00});
  EXPECT_EQ(back.removal[2].directions[1], Eigen::Vector3d::UnitX());
  ASSERT_TRUE(back.motion);
  EXPECT_EQ(back.motion->feasible, rs.motion->feasible);
  EXPECT_EQ(back.motion->set_masks, rs.motion->set_masks);
  ASSERT_EQ(back.motion->uncertainty.size(), 5U);
  EXPECT_DOUBLE_EQ(back.motion->uncertainty[4].pick, 4.0);
  ASSERT_EQ(back.motion->uncertainty[4].assembly.size(), 2U);
  EXPECT_EQ(back.motion->uncertainty[4].assembly[1].with, sequencing::testing::mask_of({0}));
  EXPECT_DOUBLE_EQ(back.motion->uncertainty[4].assembly[1].score, 8.0);
  EXPECT_EQ(back.motion->uncertainty[4].assembly[0].transport, std::optional<double>(0.5));
  EXPECT_FALSE(back.motion->uncertainty[4].assembly[1].transport);
  EXPECT_EQ(back.motion->reasons, rs.motion->reasons);
  ASSERT_EQ(back.findings.size(), 1U);
  EXPECT_EQ(back.findings[0].kind, "interference");
  EXPECT_EQ(to_json(back), doc);
}

TEST(RelationsIo, MasksAreHexNumbersWithBitZeroLast) {
  const json doc = to_json(full_product());
  EXPECT_EQ(doc["removal"][2]["free_mask"][0], "1");
  EXPECT_EQ(doc["removal"][2]["free_mask"][1], "2");
  EXPECT_EQ(doc["motion"]["sets"][1][0], "19");  // parts 0, 3, 4
  EXPECT_EQ(mask_to_hex({0x1ULL, 0xABULL}, 72), "ab0000000000000001");
}

TEST(RelationsIo, MasksMayBeArraysOfBits) {
  json doc = to_json(full_product());
  doc["removal"][2]["free_mask"][1] = json::array({0, 1});
  doc["removal"][2]["free_mask"][0] = "0x1";
  const RelationSet rs = relations_from_json(doc, "bits");
  EXPECT_EQ(rs.removal[2].free_mask[1], std::vector<std::uint64_t>{0b10});
  EXPECT_EQ(rs.removal[2].free_mask[0], std::vector<std::uint64_t>{0b01});
}

TEST(RelationsIo, MinimalHandWrittenFileWorks) {
  const RelationSet rs = relations_from_json(minimal_document(), "minimal");
  EXPECT_EQ(rs.size(), 3);
  EXPECT_EQ(rs.base_index(), 0);
  EXPECT_EQ(rs.method, DocMethod::table);
  EXPECT_EQ(rs.doc_table, rs.doc);  // derived: the table method fills doc
  EXPECT_EQ(rs.doc_kinematic.size(), 0);
  EXPECT_EQ(rs.free_motion[0].size(), 0);
  EXPECT_TRUE(rs.removal.empty());
  EXPECT_FALSE(rs.motion);
}

TEST(RelationsIo, DocKinematicIsDerivedFromFreeMotions) {
  json doc = minimal_document();
  json free_motion = json::array();
  for (int j = 0; j < 12; ++j) free_motion.push_back(json::parse(j < 3 ? "[[0,1,1],[1,0,0],[1,0,0]]" : "[[0,0,0],[0,0,0],[0,0,0]]"));
  doc["matrices"]["free_motion"] = free_motion;
  const RelationSet rs = relations_from_json(doc, "derived");
  EXPECT_EQ(rs.doc_kinematic(0, 1), 9);  // 12 - 3 free motions
  EXPECT_EQ(rs.doc_kinematic(1, 2), 0);  // no contact
}

TEST(RelationsIo, RemovalMayLeaveOutTheBase) {
  json doc = to_json(full_product());
  doc["removal"].erase(0);
  const RelationSet rs = relations_from_json(doc, "no-base-removal");
  ASSERT_EQ(rs.removal.size(), 5U);
  EXPECT_TRUE(rs.removal[0].directions.empty());
  doc["removal"].erase(0);
  EXPECT_EQ(error_of(doc), "in.json: removal has no entry for part \"a\"");
}

TEST(RelationsIo, ReadsFilesAndNamesMalformedOnes) {
  const auto dir = std::filesystem::temp_directory_path() / "asmplan_relations_io_test";
  std::filesystem::create_directories(dir);
  const auto good = dir / "good.json";
  std::ofstream(good) << to_json(full_product()).dump();
  EXPECT_EQ(read_relations(good).size(), 5);
  const auto bad = dir / "bad.json";
  std::ofstream(bad) << "{\n  \"parts\": [1, 2,\n}";
  try {
    read_relations(bad);
    FAIL() << "no error";
  } catch (const RelationsFormatError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(bad.string() + ": malformed JSON: parse error at line 3, column 1", 0), 0U) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
  EXPECT_THROW(read_relations(dir / "missing.json"), RelationsFormatError);
  std::filesystem::remove_all(dir);
}

TEST(RelationsIo, BadInputNamesTheField) {
  auto with = [](auto change) {
    json doc = minimal_document();
    change(doc);
    return error_of(doc);
  };
  EXPECT_EQ(with([](json& d) { d["format"] = "asmplan.plan"; }),
            "in.json: format is \"asmplan.plan\", expected \"asmplan.relations\"");
  EXPECT_EQ(with([](json& d) { d["version"] = 4; }), "in.json: version is 4, this reader understands versions 1 to 3");
  EXPECT_EQ(with([](json& d) { d["version"] = 0; }), "in.json: version is 0, this reader understands versions 1 to 3");
  EXPECT_EQ(with([](json& d) { d.erase("matrices"); }), "in.json: matrices is missing");
  EXPECT_EQ(with([](json& d) { d["matrices"].erase("free"); }), "in.json: matrices.free is missing");
  EXPECT_EQ(with([](json& d) { d["matrices"]["doc"].erase(2); }),
            "in.json: matrices.doc has 2 rows, expected 3 (one per part)");
  EXPECT_EQ(with([](json& d) { d["matrices"]["free"][1].erase(0); }),
            "in.json: matrices.free[1] must be a row of 3 entries (one per part)");
  EXPECT_EQ(with([](json& d) { d["matrices"]["contact"][0][1] = 2; d["matrices"]["contact"][1][0] = 2; }),
            "in.json: matrices.contact[0][1] must be in 0..1, got 2");
  EXPECT_EQ(with([](json& d) { d["matrices"]["free"][2][0] = 0.5; }),
            "in.json: matrices.free[2][0] must be an integer, got 0.5");
  EXPECT_EQ(with([](json& d) { d["matrices"]["doc"][0][1] = 13; }), "in.json: matrices.doc[0][1] must be in 0..12, got 13");
  EXPECT_EQ(with([](json& d) { d["matrices"]["contact"][0][1] = 0; }),
            "in.json: matrices.contact is not symmetric: [0][1] = 0 but [1][0] = 1");
  EXPECT_EQ(with([](json& d) { d["parts"][0]["base"] = false; }),
            "in.json: parts has no base part (set \"base\": true on exactly one part)");
  EXPECT_EQ(with([](json& d) { d["parts"][2]["base"] = true; }),
            "in.json: parts has 2 base parts (\"base\", \"screw\"), expected exactly one");
  // Issue 12: a number is not a flag (it read as true and was reported as a second base part).
  EXPECT_EQ(with([](json& d) { d["parts"][2]["base"] = 1; }), "in.json: parts[2].base must be true or false, got 1");
  // Issue 12: unknown keys were silently dropped; a misspelt optional field must not vanish.
  EXPECT_EQ(with([](json& d) { d["tolerence"] = 0.1; }), "in.json: tolerence is not a field of this object (misspelt?)");
  EXPECT_EQ(with([](json& d) { d["parts"][1]["volumes"] = 1.0; }),
            "in.json: parts[1].volumes is not a field of this object (misspelt?)");
  EXPECT_EQ(with([](json& d) { d["matrices"]["free_motions"] = json::array(); }),
            "in.json: matrices.free_motions is not a field of this object (misspelt?)");
  EXPECT_EQ(with([](json& d) { d["parts"][2]["name"] = "pin"; }), "in.json: parts[2].name \"pin\" is used by two parts");
  EXPECT_EQ(with([](json& d) { d["parts"][1]["label"] = "rivet"; }),
            "in.json: parts[1].label of part \"pin\" is \"rivet\", expected screw, bolt, nut, plate or graspable");
  EXPECT_EQ(with([](json& d) { d["parts"][1].erase("centroid"); }), "in.json: parts[1].centroid is missing");
  EXPECT_EQ(with([](json& d) { d["parts"][1]["centroid"] = json::array({1, 2}); }),
            "in.json: parts[1].centroid must be an array of 3 numbers");
  EXPECT_EQ(with([](json& d) { d["parts"] = json::array(); }), "in.json: parts is empty");
  EXPECT_EQ(with([](json& d) { d["matrices"]["free_motion"] = json::array({1}); }),
            "in.json: matrices.free_motion has 1 entries, expected 12 (one matrix per elementary motion)");
  EXPECT_EQ(error_of(json::array()), "in.json: (document) must be a JSON object");
}

TEST(RelationsIo, BadOptionalSectionsNameTheField) {
  auto with = [](auto change) {
    json doc = to_json(full_product());
    change(doc);
    return error_of(doc);
  };
  EXPECT_EQ(with([](json& d) { d["removal"][1]["free_mask"][0] = "4"; }),
            "in.json: removal[1].free_mask[0] sets bit 2 but there are only 2 directions");
  EXPECT_EQ(with([](json& d) { d["removal"][1]["free_mask"][0] = "xyz"; }),
            "in.json: removal[1].free_mask[0] must be a hexadecimal mask, got \"xyz\"");
  EXPECT_EQ(with([](json& d) { d["removal"][1]["free_mask"].erase(0); }),
            "in.json: removal[1].free_mask has 4 entries, expected 5 (one mask per part)");
  EXPECT_EQ(with([](json& d) { d["contacts"][0]["category"] = "glue"; }),
            "in.json: contacts[0].category \"glue\" is not a contact category");
  EXPECT_EQ(with([](json& d) { d["contacts"][0]["moving"] = 3; }),
            "in.json: contacts[0] is a contact between \"base\" and \"s1\" but matrices.contact says they do not touch");
  EXPECT_EQ(with([](json& d) { d["motion"]["uncertainty"][1]["assembly"][0]["with"] = "2"; }),
            "in.json: motion.uncertainty[1].assembly[0].with contains the part itself");
  EXPECT_EQ(with([](json& d) { d["motion"]["sets"].erase(0); }),
            "in.json: motion.sets has 4 entries, expected 5 (one list of motion sets per part)");
  EXPECT_EQ(with([](json& d) { d["motion"]["uncertainty"][0]["pick"] = -1; }),
            "in.json: motion.uncertainty[0].pick must not be negative, got -1");
  EXPECT_EQ(with([](json& d) { d["motion"]["uncertainty"][4]["assembly"][0]["transport"] = -2; }),
            "in.json: motion.uncertainty[4].assembly[0].transport must not be negative, got -2");
  EXPECT_EQ(with([](json& d) { d["motion"]["reasons"].erase(0); }),
            "in.json: motion.reasons has 4 entries, expected 5 (one entry per part)");
}

TEST(RelationsIo, SetDetailsKeepTheWayAPartCameIn) {
  RelationSet rs = full_product();
  for (const auto& sets : rs.motion->set_masks)
    rs.motion->set_details.emplace_back(sets.size(), MotionData::SetDetail{0, "gripper", {}, {1, 0, 0, 0}, "", "", "", {}});
  rs.motion->set_details[1][0].insertion = Eigen::Vector3d(0.0, 0.6, -0.8);
  const json doc = to_json(rs);
  const RelationSet back = relations_from_json(doc, "details");
  EXPECT_EQ(back.motion->set_details[1][0].insertion, std::optional<Eigen::Vector3d>(Eigen::Vector3d(0.0, 0.6, -0.8)));
  EXPECT_FALSE(back.motion->set_details[0][0].insertion);
  EXPECT_FALSE(doc["motion"]["set_details"][0][0].contains("insertion"));
  json bad = doc;
  bad["motion"]["set_details"][1][0]["insertion"] = json::array({0, 0, 2});
  EXPECT_EQ(error_of(bad), "in.json: motion.set_details[1][0].insertion must have unit length");
}

TEST(RelationsIo, AVersionOneMotionSectionReadsAsBefore) {
  // A v1 file has no per-entry transport, set-detail pick/transport policies or reasons.
  json doc = to_json(full_product());
  doc["version"] = 1;
  doc["motion"].erase("reasons");
  doc["motion"]["uncertainty"][4]["assembly"][0].erase("transport");
  const RelationSet back = relations_from_json(doc, "v1");
  ASSERT_TRUE(back.motion);
  EXPECT_FALSE(back.motion->uncertainty[4].assembly[0].transport);
  EXPECT_TRUE(back.motion->reasons.empty());
}

TEST(RelationsIo, CsvHasPartNamesAsHeaders) {
  const RelationSet rs = relations_from_json(minimal_document(), "csv");
  EXPECT_EQ(relations_csv(rs.doc, rs.parts), ",base,pin,screw\nbase,0,8,10\npin,8,0,0\nscrew,10,0,0\n");
  std::set<std::string> files;
  for (const auto& [name, text] : relations_csv_files(full_product())) files.insert(name);
  for (const char* name : {"contact.csv", "doc_kinematic.csv", "free_-Rz.csv"}) EXPECT_TRUE(files.contains(name)) << name;
  const std::vector<std::string> names = relations_csv_names();
  EXPECT_EQ(names.size(), 17U);  // contact, free, doc, doc_table, doc_kinematic and the 12 free_<motion>
  for (const auto& name : files) EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
}

TEST(PartGraph, EdgesAreTheContactsWithTheirProperties) {
  const RelationSet rs = full_product();
  const PartGraph graph = build_part_graph(rs);
  EXPECT_EQ(boost::num_vertices(graph), 5U);
  EXPECT_EQ(boost::num_edges(graph), 6U);
  EXPECT_EQ(graph[2].name, "b");
  const auto [with_contact, found] = boost::edge(0, 1, graph);
  ASSERT_TRUE(found);
  EXPECT_EQ(graph[with_contact].category, Category::cylinder);
  EXPECT_EQ(graph[with_contact].doc_kinematic, 7);
  EXPECT_DOUBLE_EQ(graph[with_contact].area, 12.5);
  const auto [without, found2] = boost::edge(2, 3, graph);
  ASSERT_TRUE(found2);
  EXPECT_EQ(graph[without].category, Category::other);
  EXPECT_EQ(graph[without].doc_table, 10);
  EXPECT_FALSE(boost::edge(1, 3, graph).second);
}

TEST(PartGraph, DotNamesPartsAndContacts) {
  const std::string dot = part_graph_dot(full_product());
  EXPECT_NE(dot.find("0 [label=\"base\\nplate\", style=bold];"), std::string::npos) << dot;
  EXPECT_NE(dot.find("0 -- 1 [label=\"cylinder 8/7\"];"), std::string::npos) << dot;
  EXPECT_NE(dot.find("2 -- 3 [label=\"other 10/10\"];"), std::string::npos) << dot;
}

}  // namespace
}  // namespace asmplan::relations
