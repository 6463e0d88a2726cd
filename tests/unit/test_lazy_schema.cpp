// Schemas registered as functions (SchemaSource, issue 23): built at the first use only —
// validating a run file's entity, `describe` — and then the same as a schema given whole:
// complete `describe` output, the same input errors, a material's density added.

#include <gtest/gtest.h>

#include <chord/app/describe.hpp>
#include <chord/errors.hpp>
#include <chord/registry.hpp>
#include <chord/value.hpp>
#include <memory>
#include <sstream>
#include <string>

namespace {

using namespace chord;

ParamSchema spring_schema() {
  ParamSchema s;
  s.required("k", ParamType::real, "stiffness").positive();
  s.optional("c", ParamType::real, "0", "damping").non_negative();
  return s;
}

MaterialFactory no_material() {
  return [](const ParamSet&) -> std::unique_ptr<UniaxialMaterial> { return nullptr; };
}

Value spec(std::vector<std::pair<std::string, Value>> entries) {
  return Value::map(std::move(entries), SourceMark{"run.yaml", 3, 5});
}

TEST(LazySchema, BuiltAtTheFirstUseOnlyAndOnce) {
  int calls = 0;
  Registry registry;
  registry.add_material(
      "lazy", "a material whose schema is a function",
      [&calls] {
        ++calls;
        return spring_schema();
      },
      no_material());
  registry.add_section(
      "given", "a section whose schema is given whole", spring_schema(),
      [](const SectionContext&, const ParamSet&) -> std::unique_ptr<Section> { return nullptr; });
  const RegistryEntry* lazy = registry.find(PluginKind::material, "lazy");
  ASSERT_NE(lazy, nullptr);
  EXPECT_EQ(calls, 0);
  EXPECT_FALSE(lazy->schema_source.built());
  EXPECT_TRUE(registry.find(PluginKind::section, "given")->schema_source.built());
  const ParamSchema& schema = lazy->schema();
  EXPECT_EQ(calls, 1);
  EXPECT_TRUE(lazy->schema_source.built());
  // The registry's density, added to every material, comes with it.
  ASSERT_NE(schema.find("density"), nullptr);
  EXPECT_NE(schema.find("k"), nullptr);
  EXPECT_EQ(&lazy->schema(), &schema);
  const RegistryEntry copy = *lazy;  // copies share the built schema
  EXPECT_EQ(&copy.schema(), &schema);
  EXPECT_EQ(calls, 1);
}

TEST(LazySchema, DescribeIsTheSameAsForASchemaGivenWhole) {
  Registry lazy;
  Registry given;
  lazy.add_material("spring", "a spring", spring_schema, no_material());
  given.add_material("spring", "a spring", spring_schema(), no_material());
  std::ostringstream a;
  std::ostringstream b;
  ASSERT_TRUE(describe(a, lazy, "spring"));
  ASSERT_TRUE(describe(b, given, "spring"));
  EXPECT_EQ(a.str(), b.str());
  for (const std::string name : {"k", "c", "density", "stiffness", "damping"})
    EXPECT_NE(a.str().find(name), std::string::npos) << a.str();
}

TEST(LazySchema, InputErrorsAreTheSame) {
  Registry registry;
  registry.add_material("spring", "a spring", spring_schema, no_material());
  const ParamSchema& schema = registry.find(PluginKind::material, "spring")->schema();
  const SourceMark mark{"run.yaml", 3, 9};
  const ParamSet ok = validate(schema, "material 'steel'", spec({{"k", Value::scalar("2", mark)}}));
  EXPECT_DOUBLE_EQ(ok.real("k"), 2.0);
  EXPECT_DOUBLE_EQ(ok.real("density"), 0.0);
  try {
    validate(schema, "material 'steel'", spec({{"kk", Value::scalar("2", mark)}}));
    FAIL() << "an unknown key is accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("kk"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("run.yaml"), std::string::npos) << e.what();
  }
  EXPECT_THROW(validate(schema, "material 'steel'", spec({{"k", Value::scalar("-1", mark)}})),
               InputError);
}

TEST(LazySchema, AFunctionThatThrowsIsAskedAgain) {
  int calls = 0;
  Registry registry;
  registry.add_section(
      "flaky", "throws once",
      [&calls] {
        if (++calls == 1) throw PluginError("not yet");
        return spring_schema();
      },
      [](const SectionContext&, const ParamSet&) -> std::unique_ptr<Section> { return nullptr; });
  const RegistryEntry* e = registry.find(PluginKind::section, "flaky");
  ASSERT_NE(e, nullptr);
  EXPECT_THROW(e->schema(), PluginError);
  EXPECT_NE(e->schema().find("k"), nullptr);
  EXPECT_EQ(calls, 2);
}

}  // namespace
