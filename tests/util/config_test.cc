#include "core/util/config.h"

#include <catch2/catch.hpp>

#include "core/util/check.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

enum class Shade { kLight, kDark };

const EnumNameTable<Shade>& EnumNames(Shade) {
  static const EnumNameTable<Shade> names = {{Shade::kLight, "light"}, {Shade::kDark, "dark"}};
  return names;
}

struct InnerOptions {
  double step = 0.5;
  std::vector<int> ids = {1, 2};
  void Check() const { PPC_CHECK_GT(step, 0.0); }
  template <class V>
  void VisitFields(V& v) {
    v("step", step);
    v("ids", ids);
  }
};

struct OuterOptions {
  int iterations = 100;
  std::string name = "x";
  bool flag = false;
  InnerOptions inner;
  void Check() const {
    PPC_CHECK_GE(iterations, 0);
    inner.Check();
  }
  template <class V>
  void VisitFields(V& v) {
    v("iterations", iterations);
    v("name", name);
    v("flag", flag);
    v("inner", inner);
  }
};

struct ShadeOptions {
  Shade shade = Shade::kLight;
  std::vector<Shade> more;
  void Check() const {}
  template <class V>
  void VisitFields(V& v) {
    v("shade", shade);
    v("more", more);
  }
};

TEST_CASE("Config.EnumsByName", "[util]") {
  // Read, overridden and written back by name; an unknown name names the key and the choices.
  testing::TempDir dir;
  WriteYamlFile(YAML::Load("{shade: dark, more: [light, dark]}"), dir.File("c.yaml"));
  ShadeOptions o = LoadOptions<ShadeOptions>(dir.File("c.yaml"));
  CHECK(o.shade == Shade::kDark);
  CHECK(o.more == std::vector<Shade>{Shade::kLight, Shade::kDark});
  o = LoadOptions<ShadeOptions>(dir.File("c.yaml"), {"shade=light"});
  CHECK(o.shade == Shade::kLight);
  const YAML::Node back = OptionsToYaml(o);
  CHECK(back["shade"].as<std::string>() == "light");
  CHECK(back["more"][1].as<std::string>() == "dark");
  CHECK_THROWS_AS(LoadOptions<ShadeOptions>(dir.File("c.yaml"), {"more=[dim]"}), ConfigError);
  CHECK_THROWS_WITH(LoadOptions<ShadeOptions>(dir.File("c.yaml"), {"shade=grey"}),
                    Catch::Contains("c.yaml: shade: expected one of light, dark, got 'grey'"));
  CHECK_THROWS_WITH(LoadOptions<ShadeOptions>(dir.File("c.yaml"), {"shade=[1]"}), Catch::Contains("shade"));
  CHECK(EnumName(Shade::kDark) == "dark");
  CHECK(EnumChoices<Shade>() == "light, dark");
}

TEST_CASE("Config.Nominal", "[util]") {
  testing::TempDir dir;
  WriteYamlFile(YAML::Load("iterations: 7\ninner: {step: 0.25, ids: [3]}\n"), dir.File("c.yaml"));
  const YAML::Node node = LoadConfigYaml(dir.File("c.yaml"), {"name=abc", "inner.step=2"});
  OuterOptions o;
  ReadOptions(node, "c.yaml:", &o);
  CHECK(o.iterations == 7);
  CHECK(o.name == "abc");
  CHECK(o.inner.step == 2.0);
  CHECK(o.inner.ids == std::vector<int>{3});
  CHECK_FALSE(o.flag);
}

TEST_CASE("Config.RoundTrip", "[util]") {
  OuterOptions o;
  o.iterations = 3;
  o.inner.ids = {4, 5, 6};
  OuterOptions back;
  ReadOptions(OptionsToYaml(o), "", &back);
  CHECK(back.iterations == 3);
  CHECK(back.inner.ids == o.inner.ids);
  CHECK(OptionsHash(o) == OptionsHash(back));
  CHECK(OptionsHash(o) != OptionsHash(OuterOptions{}));
}

TEST_CASE("Config.Errors", "[util]") {
  OuterOptions o;
  REQUIRE_THROWS_WITH(ReadOptions(YAML::Load("inner: {stepp: 1}"), "f.yaml:", &o),
                      Catch::Contains("f.yaml: inner.stepp: unknown key"));
  REQUIRE_THROWS_WITH(ReadOptions(YAML::Load("iterations: many"), "f.yaml:", &o),
                      Catch::Contains("f.yaml: iterations: expected a value of type integer"));
  REQUIRE_THROWS_WITH(ReadOptions(YAML::Load("inner: {step: -1}"), "f.yaml:", &o), Catch::Contains("step > 0.0"));
  REQUIRE_THROWS_AS(LoadConfigYaml("/nonexistent.yaml"), IoError);
  REQUIRE_THROWS_AS(LoadConfigYaml("", {"novalue"}), ConfigError);
}

// Inputs from fuzz/yaml_config that made yaml-cpp's own exceptions escape instead of a ConfigError.
TEST_CASE("Config.KeyBelowAValueAndNonScalarKeys", "[util]") {
  testing::TempDir dir;
  WriteYamlFile(YAML::Load("iterations: 7\ninner: {step: 0.25}\n"), dir.File("c.yaml"));
  REQUIRE_THROWS_MATCHES(LoadConfigYaml(dir.File("c.yaml"), {"iterations.x=1"}), ConfigError,
                         Catch::Matchers::Message("override 'iterations.x=1': 'iterations' holds a value, not a "
                                                  "section of keys"));
  REQUIRE_THROWS_WITH(LoadConfigYaml(dir.File("c.yaml"), {"inner.step.deeper.x=1"}),
                      Catch::Contains("'step' holds a value"));
  CHECK(LoadConfigYaml(dir.File("c.yaml"), {"inner.new.x=1"})["inner"]["new"]["x"].as<int>() == 1);
  OuterOptions o;
  REQUIRE_THROWS_AS(ReadOptions(YAML::Load("{[1, 2]: 3}"), "f.yaml:", &o), ConfigError);
  REQUIRE_THROWS_WITH(ReadOptions(YAML::Load("{[1, 2]: 3}"), "f.yaml:", &o),
                      Catch::Contains("f.yaml: a key is not a name"));
  REQUIRE_THROWS_WITH(ReadOptions(YAML::Load("inner: {{a: 1}: 2}"), "f.yaml:", &o),
                      Catch::Contains("f.yaml: inner: a key is not a name"));
}

}  // namespace
}  // namespace ppc
