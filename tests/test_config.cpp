#include <gtest/gtest.h>

#include "uwblast/core/config.hpp"

using namespace uwb::config;

namespace {
Section schema() {
  Section root;
  root.string("kind").one_of({"a", "b"});
  auto& d = root.sub("dem", "DEM");
  d.real("dt", "s").def(1e-6).gt(0);
  d.integer("n").def(4LL).ge(1).le(10);
  d.boolean("on").def(true);
  d.vec3("g", "m/s^2").def(std::vector<double>{0, 0, -9.81});
  d.string("law").def(std::string("hertz")).one_of({"hertz", "linear"});
  auto& w = d.array("wall", "walls");
  w.variant_key = "shape";
  w.string("shape").one_of({"plane", "box"});
  w.variant("plane", "normal", Type::Vec3, "-");
  w.variant("box", "lo", Type::Vec3, "m");
  root.sub("req", "").real("x", "m");  // required key
  return root;
}

std::vector<Diagnostic> errors_in(const std::string& name, const std::string& text) {
  try {
    Document::from_string(text, name).validate(schema());
  } catch (const ConfigError& e) {
    return e.diagnostics();
  }
  return {};
}
std::vector<Diagnostic> errors(const std::string& text) { return errors_in("t.toml", text); }
}  // namespace

TEST(Config, DefaultsAndAccess) {
  auto t = Document::from_string("kind = \"a\"\n[req]\nx = 2\n[dem]\nn = 7\n", "t.toml").validate(schema());
  EXPECT_DOUBLE_EQ(t.real("dem.dt"), 1e-6);
  EXPECT_EQ(t.integer("dem.n"), 7);
  EXPECT_TRUE(t.sub("dem").is_set("n"));
  EXPECT_FALSE(t.sub("dem").is_set("dt"));
  EXPECT_EQ(t.sub("dem").where("n"), "t.toml:5");
  EXPECT_DOUBLE_EQ(t.real("req.x"), 2.0);  // integer accepted for a real
  EXPECT_DOUBLE_EQ(t.sub("dem").vec3("g").z, -9.81);
  EXPECT_TRUE(t.sub("dem").array("wall").empty());
}

TEST(Config, EveryErrorAtOnceWithPositions) {
  auto d = errors("kind = \"c\"\n[dem]\ndtt = 1\nn = 1.5\ndt = -1\nlaw = \"cubic\"\n");
  ASSERT_EQ(d.size(), 6u);  // kind, dtt, n, dt, law, missing req.x
  std::string all;
  for (auto& x : d) all += x.format() + "\n";
  EXPECT_NE(all.find("t.toml:1:8: key 'kind': value \"c\" not allowed; one of: a, b"), std::string::npos) << all;
  EXPECT_NE(all.find("t.toml:3:1: key 'dem.dtt': unknown key in [dem] (did you mean 'dt'?)"), std::string::npos) << all;
  EXPECT_NE(all.find("t.toml:4:5: key 'dem.n': value 1.5 has the wrong type; expected integer"), std::string::npos) << all;
  EXPECT_NE(all.find("t.toml:5:6: key 'dem.dt': value -1 out of range; allowed: > 0 s"), std::string::npos) << all;
  EXPECT_NE(all.find("key 'dem.law': value \"cubic\" not allowed; one of: hertz, linear"), std::string::npos) << all;
  EXPECT_NE(all.find("key 'req.x': missing required key (real, m)"), std::string::npos) << all;
}

TEST(Config, VariantKeysOnlyForTheirShape) {
  auto d = errors_in("t", "kind = \"a\"\n[req]\nx = 1\n[[dem.wall]]\nshape = \"plane\"\nlo = [0, 0, 0]\n");
  ASSERT_EQ(d.size(), 2u);  // lo is a box key; plane lacks its required normal
  EXPECT_NE((d[0].format() + d[1].format()).find("t:6:1: key 'dem.wall[0].lo': unknown key"), std::string::npos)
      << d[0].format() << d[1].format();
  auto ok = Document::from_string("kind = \"a\"\n[req]\nx = 1\n[[dem.wall]]\nshape = \"box\"\nlo = [0, 0, 1]\n", "t")
                .validate(schema());
  EXPECT_DOUBLE_EQ(ok.sub("dem").array("wall")[0].vec3("lo").z, 1.0);
}

TEST(Config, Vec3NeedsThreeValues) {
  auto d = errors("kind = \"a\"\n[req]\nx = 1\n[dem]\ng = [1, 2]\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].message.find("has 2 values; allowed: exactly 3"), std::string::npos) << d[0].message;
}

TEST(Config, OverridesAreCheckedAndNamed) {
  auto doc = Document::from_string("kind = \"a\"\n[req]\nx = 1\n", "t.toml");
  doc.apply_overrides({"dem.dt=2e-6", "dem.law=linear"});
  auto t = doc.validate(schema());
  EXPECT_DOUBLE_EQ(t.real("dem.dt"), 2e-6);
  EXPECT_EQ(t.str("dem.law"), "linear");  // a bare word is taken as a string
  EXPECT_EQ(t.sub("dem").where("dt"), "--set dem.dt");
  auto bad = Document::from_string("kind = \"a\"\n[req]\nx = 1\n", "t.toml");
  bad.apply_overrides({"dem.dt=-3"});
  try {
    bad.validate(schema());
    FAIL() << "accepted a negative dt";
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].format(), "--set: key 'dem.dt': value -3 out of range; allowed: > 0 s");
  }
}

TEST(Config, SyntaxErrorHasPosition) {
  try {
    Document::from_string("kind = \n", "t.toml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.diagnostics()[0].line, 1);
    EXPECT_NE(e.diagnostics()[0].message.find("TOML syntax error"), std::string::npos);
  }
}

TEST(Config, MissingFileIsClear) {
  try {
    Document::from_file("/nonexistent/case.toml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.diagnostics()[0].format(), "/nonexistent/case.toml: cannot open the case file");
  }
}
