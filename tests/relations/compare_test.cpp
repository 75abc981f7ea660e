// --compare rows and per-category agreement on hand-made relation sets.
#include "relations/compare.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace asmplan::relations {
namespace {

Contact make_contact(int reference, int moving, Category category, int table, int kinematic) {
  Contact c;
  c.reference = reference;
  c.moving = moving;
  c.category = category;
  c.doc_table = table;
  c.doc_kinematic = kinematic;
  for (int j = 0; j < 12 - kinematic; ++j) c.free_motion[static_cast<std::size_t>(j)] = true;
  return c;
}

/// Three parts: a-b a plane contact where both methods agree, b-c a cylinder they disagree on.
RelationSet three_parts() {
  RelationSet rs;
  for (int i = 0; i < 3; ++i) rs.parts.push_back({i, std::string(1, static_cast<char>('a' + i)), "graspable", i == 0});
  rs.free = IntMatrix::Ones(3, 3);
  rs.free(1, 2) = 0;  // c cannot leave b
  for (const auto& [i, k, cat, t, kin] : std::vector<std::tuple<int, int, Category, int, int>>{
           {0, 1, Category::plane, 5, 5}, {1, 0, Category::plane, 5, 5},
           {1, 2, Category::cylinder, 8, 10}, {2, 1, Category::cylinder, 8, 10}})
    rs.contacts.push_back(make_contact(i, k, cat, t, kin));
  return rs;
}

TEST(CompareMethods, OneRowPerUnorderedPairWithRemovabilityBothWays) {
  const Comparison c = compare_methods({{"toy", three_parts()}});
  ASSERT_EQ(c.rows.size(), 2U);
  EXPECT_EQ(c.rows[0].reference, "a");
  EXPECT_EQ(c.rows[0].moving, "b");
  EXPECT_TRUE(c.rows[0].moving_removable);
  EXPECT_EQ(c.rows[1].category, Category::cylinder);
  EXPECT_FALSE(c.rows[1].moving_removable);
  EXPECT_TRUE(c.rows[1].reference_removable);
  EXPECT_EQ(free_motion_names(c.rows[1].free_motion), "+Tx -Tx");
}

TEST(CompareMethods, SummaryAcrossAssemblies) {
  RelationSet other = three_parts();
  other.contacts[2].doc_kinematic = other.contacts[3].doc_kinematic = 8;  // agrees here
  const Comparison c = compare_methods({{"first", three_parts()}, {"second", other}});
  ASSERT_EQ(c.rows.size(), 4U);
  EXPECT_EQ(c.rows[2].assembly, "second");
  ASSERT_EQ(c.categories.size(), 2U);
  EXPECT_EQ(c.categories[0].category, Category::plane);
  EXPECT_EQ(c.categories[0].pairs, 2);
  EXPECT_EQ(c.categories[0].agree, 2);
  EXPECT_EQ(c.categories[1].category, Category::cylinder);
  EXPECT_EQ(c.categories[1].pairs, 2);
  EXPECT_EQ(c.categories[1].agree, 1);
  EXPECT_DOUBLE_EQ(c.categories[1].mean_difference, 1.0);  // (2 + 0) / 2
  EXPECT_EQ(c.total.pairs, 4);
  EXPECT_EQ(c.total.agree, 3);
  EXPECT_DOUBLE_EQ(c.total.mean_absolute_difference, 0.5);
}

TEST(CompareMethods, CsvAndPrintedTables) {
  const Comparison c = compare_methods({{"toy, v2", three_parts()}});
  const std::string csv = comparison_csv(c);
  EXPECT_EQ(csv,
            "assembly,reference,moving,category,doc_table,doc_kinematic,difference,free_motions,moving_removable,"
            "reference_removable\n"
            "\"toy, v2\",a,b,plane,5,5,0,+Tx -Tx +Ty -Ty +Tz -Tz +Rx,1,1\n"
            "\"toy, v2\",b,c,cylinder,8,10,2,+Tx -Tx,0,1\n");
  EXPECT_EQ(comparison_summary_csv(c),
            "category,pairs,agree,agreement,mean_difference,mean_absolute_difference\n"
            "plane,1,1,1.0000,0.0000,0.0000\n"
            "cylinder,1,0,0.0000,2.0000,2.0000\n"
            "all,2,1,0.5000,1.0000,1.0000\n");
  std::ostringstream printed;
  print_comparison(c, printed);
  EXPECT_NE(printed.str().find("cylinder     1      0      0.0 %"), std::string::npos) << printed.str();
  EXPECT_NE(printed.str().find("no/yes"), std::string::npos);
}

TEST(PrintRelations, PairsBlockedPairsRemovablePartsAndFindings) {
  RelationSet rs = three_parts();
  rs.tolerance = 0.25;
  // Two candidate directions per part; bit j of free_mask[i] = direction j free w.r.t. part i.
  for (int k = 0; k < 3; ++k) rs.removal.push_back({k, {Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()}, {{3}, {3}, {3}}});
  rs.removal[1].free_mask = {{1}, {3}, {2}};  // b: +z free of a, -z free of c, none free of both
  rs.removal[2].free_mask = {{1}, {0}, {3}};  // c: blocked by b (X^cf(b, c) = 0)
  rs.findings.push_back({"isolated", "part 'x' touches no other part"});
  std::ostringstream out;
  print_relations(rs, out);
  const std::string text = out.str();
  EXPECT_NE(text.find("3 parts, 2 contacting pairs, tolerance 0.2500 mm, doc by table, contact frames"), std::string::npos)
      << text;
  EXPECT_NE(text.find("b         c         cylinder     8     10    0.00         no/yes"), std::string::npos) << text;
  EXPECT_NE(text.find("X^cf = 0 (no straight way out):\n  c from b\n"), std::string::npos) << text;
  EXPECT_NE(text.find("all other parts): a\n"), std::string::npos) << text;
  EXPECT_NE(text.find("findings:\n  isolated: part 'x' touches no other part\n"), std::string::npos) << text;
}

TEST(CompareMethods, NoContactsGivesEmptyTables) {
  RelationSet rs;
  rs.parts.push_back({0, "alone", "graspable", true});
  const Comparison c = compare_methods({{"single", rs}});
  EXPECT_TRUE(c.rows.empty());
  EXPECT_TRUE(c.categories.empty());
  EXPECT_EQ(c.total.pairs, 0);
  EXPECT_EQ(comparison_summary_csv(c), "category,pairs,agree,agreement,mean_difference,mean_absolute_difference\n"
                                       "all,0,0,0.0000,0.0000,0.0000\n");
}

}  // namespace
}  // namespace asmplan::relations
