// How the report shows summary keys: 4 significant digits, units from the key's suffix, groups,
// nested objects as tables.
#include <gtest/gtest.h>

#include "uwblast/analysis/report_format.hpp"

using namespace uwb::analysis;

TEST(ReportFormat, NumbersToFourSignificantDigits) {
  EXPECT_EQ(format_number(25.686000850315537), "25.69");
  EXPECT_EQ(format_number(0.17), "0.17");
  EXPECT_EQ(format_number(2400.0), "2400");
  EXPECT_EQ(format_number(-3.14159), "-3.142");
  EXPECT_EQ(format_number(0.000123456), "0.0001235");
  EXPECT_EQ(format_number(1.5e-7), "1.5 × 10<sup>−7</sup>");
  EXPECT_EQ(format_number(3.5e7), "3.5 × 10<sup>7</sup>");
  EXPECT_EQ(format_number(123456.0), "1.235 × 10<sup>5</sup>");
  EXPECT_EQ(format_number(NAN), "–");
}

TEST(ReportFormat, ValuesIntegersNestedObjectsAndLists) {
  EXPECT_EQ(format_value(nlohmann::json(1331)), "<span class=\"count\">1331</span>");
  EXPECT_EQ(format_value(nlohmann::json(1234567)),
            "<span class=\"count\">1\u2009234\u2009567</span>");
  EXPECT_EQ(format_value(nlohmann::json(25.686000850315537)), "<span class=\"num\">25.69</span>");
  EXPECT_EQ(format_value(nlohmann::json(nullptr)), "–");
  EXPECT_EQ(format_value(nlohmann::json("a<b")), "a&lt;b");
  const auto layers = nlohmann::json::parse(R"({"lower": 12.3456789, "upper": 0.5})");
  EXPECT_EQ(format_value(layers),
            "<table class=\"sub\"><tr><th>lower</th><td><span class=\"num\">12.35</span></td></tr>"
            "<tr><th>upper</th><td><span class=\"num\">0.5</span></td></tr></table>");
  EXPECT_EQ(format_value(nlohmann::json::parse("[1.23456, 2]")),
            "<span class=\"num\">1.235</span>, <span class=\"count\">2</span>");
}

// A list of records with the same keys (the field bench's holes): one row each, a column a key
// with its unit.
TEST(ReportFormat, RecordsAsOneRowEach) {
  const auto holes = nlohmann::json::parse(
      R"([{"t_fire_ms": 0, "energy_J": 921438.6}, {"t_fire_ms": 25, "energy_J": 921438.6}])");
  EXPECT_EQ(format_value(holes),
            "<table class=\"sub\"><tr><th></th><th>energy_J (J)</th><th>t_fire_ms (ms)</th></tr>"
            "<tr><th>0</th><td><span class=\"num\">9.214 × 10<sup>5</sup></span></td><td><span "
            "class=\"count\">0</span></td></tr>"
            "<tr><th>1</th><td><span class=\"num\">9.214 × 10<sup>5</sup></span></td><td><span "
            "class=\"count\">25</span></td></tr></table>");
  // Records that differ in their keys stay one table each.
  const auto mixed = nlohmann::json::parse(R"([{"a": 1}, {"b": 2}])");
  EXPECT_EQ(format_value(mixed).find("<tr><th></th>"), std::string::npos);
  EXPECT_NE(format_value(mixed).find("<tr><th>0</th><td><table"), std::string::npos);
}

TEST(ReportFormat, UnitsFromTheKeysSuffix) {
  EXPECT_EQ(unit_of("max_throw_mm"), "mm");
  EXPECT_EQ(unit_of("t_front_100mm_ms"), "ms");
  EXPECT_EQ(unit_of("peak_vx_front_mps"), "m/s");
  EXPECT_EQ(unit_of("bubble_max_volume_m3"), "m³");
  EXPECT_EQ(unit_of("charge_pressure_Pa"), "Pa");
  EXPECT_EQ(unit_of("coupling_s_per_fluid_step"), "s per fluid step");
  EXPECT_EQ(unit_of("wall_s"), "s");
  EXPECT_EQ(unit_of("charge_mass_g"), "g");
  EXPECT_EQ(unit_of("blocks_thrown_ahead"), "blocks");
  EXPECT_EQ(unit_of("top_group_blocks"), "blocks");
  EXPECT_EQ(unit_of("dem_steps"), "steps");
  EXPECT_EQ(unit_of("eta"), "");
  EXPECT_EQ(label_of("bubble_rmax_mm"), "bubble rmax");
  EXPECT_EQ(label_of("max_throw_mm"), "furthest block centre ahead of the front face");
}

TEST(ReportFormat, KeysFallInTheirGroups) {
  for (const char* k :
       {"blocks_moved", "blocks_thrown_ahead", "max_throw_mm", "throw_p90_mm",
        "lateral_spread_p90_mm", "pile_extent_lateral_mm", "layer_mean_throw_mm", "t_all_rest_ms"})
    EXPECT_EQ(group_of(k), "pile") << k;
  for (const char* k : {"peak_vx_front_mps", "t_peak_vz_top_ms", "max_rise_top_mm",
                        "t_front_100mm_ms", "t_top_fallen_ms", "front_group_blocks"})
    EXPECT_EQ(group_of(k), "velocities") << k;
  for (const char* k : {"bubble_first_period_ms", "bubble_max_volume_m3"})
    EXPECT_EQ(group_of(k), "bubble") << k;
  for (const char* k : {"charge_energy_J", "charge_mass_g", "eta", "hole_charges", "holes_fired",
                        "explosive", "powder_factor_kg_m3"})
    EXPECT_EQ(group_of(k), "charge") << k;
  for (const char* k : {"wall_s", "dem_steps", "fluid_steps", "cells", "dem_s_per_fluid_step",
                        "dem_wakes_by_load", "vtk_frames"})
    EXPECT_EQ(group_of(k), "cost") << k;
  for (const char* k : {"case", "status", "t_front_100mm_ms_reason"})
    EXPECT_EQ(group_of(k), "") << k;
  EXPECT_EQ(group_of("repose_angle_deg"), "other");
  EXPECT_EQ(result_groups().back().id, std::string("other"));
}

TEST(ReportFormat, KnownKeysInReadingOrderOthersAfter) {
  EXPECT_EQ(in_report_order({"zeta_mm", "throw_p90_mm", "alpha", "blocks_total", "max_throw_mm"}),
            (std::vector<std::string>{"blocks_total", "max_throw_mm", "throw_p90_mm", "zeta_mm",
                                      "alpha"}));
}
