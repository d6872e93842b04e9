#include "selfmodel/core/config.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <unistd.h>

using namespace selfmodel;
namespace fs = std::filesystem;

namespace demo {

enum class Method { kModelFree, kDyna };
inline const EnumNames<Method>& enum_names(Method) {
  static const EnumNames<Method> names{{Method::kModelFree, "model_free"}, {Method::kDyna, "dyna"}};
  return names;
}

struct AdamOptions {
  double beta1 = 0.9;
  double beta2 = 0.999;
  float eps = 1e-8f;
  template <class V>
  void visit(V& v) {
    v("beta1", beta1, "first-moment decay", Range::closed_open(0.0, 1.0));
    v("beta2", beta2, "second-moment decay", Range::closed_open(0.0, 1.0));
    v("eps", eps, "denominator guard", Range::positive());
  }
  bool operator==(const AdamOptions& o) const {
    return beta1 == o.beta1 && beta2 == o.beta2 && eps == o.eps;
  }
};

struct PpoOptions {
  double lr = 3e-4;
  int epochs = 10;
  std::int64_t total_steps = 1000000;
  std::uint64_t seed = 0;
  bool normalize = true;
  std::string name = "walk";
  std::vector<int> layers{64, 64};
  std::vector<double> gains{1.0, 0.5};
  std::vector<std::string> robots{"ant", "hopper"};
  std::optional<double> target_kl;
  Method method = Method::kDyna;
  AdamOptions adam;
  template <class V>
  void visit(V& v) {
    v("lr", lr, "Adam learning rate", Range::positive());
    v("epochs", epochs, "passes over each batch", Range::at_least(1));
    v("total_steps", total_steps, "environment steps", Range::positive());
    v("seed", seed, "root seed");
    v("normalize", normalize, "normalise observations");
    v("name", name, "run name");
    v("layers", layers, "hidden layer widths", Range::at_least(1));
    v("gains", gains, "per-layer gains", Range::non_negative());
    v("robots", robots, "robot names");
    v("target_kl", target_kl, "early-stop KL (null: off)", Range::positive());
    v("method", method, "how the policy is trained");
    v.section("adam", adam, "optimiser");
  }
  bool operator==(const PpoOptions& o) const {
    return lr == o.lr && epochs == o.epochs && total_steps == o.total_steps && seed == o.seed &&
           normalize == o.normalize && name == o.name && layers == o.layers && gains == o.gains &&
           robots == o.robots && target_kl == o.target_kl && method == o.method && adam == o.adam;
  }
};

struct AppOptions {
  std::uint64_t seed = 1;
  PpoOptions ppo;
  template <class V>
  void visit(V& v) {
    v("seed", seed, "root seed");
    v.section("ppo", ppo, "PPO settings");
  }
};

}  // namespace demo

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no ConfigError thrown)";
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

#define EXPECT_CONTAINS(s, part) EXPECT_TRUE(contains(s, part)) << "message: " << (s)

fs::path temp_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("selfmodel_config_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST(Range, ContainsAndDescribe) {
  EXPECT_TRUE(Range::positive().contains(1e-300));
  EXPECT_FALSE(Range::positive().contains(0.0));
  EXPECT_TRUE(Range::non_negative().contains(0.0));
  EXPECT_FALSE(Range::closed_open(0, 1).contains(1.0));
  EXPECT_TRUE(Range::closed(0, 1).contains(1.0));
  EXPECT_FALSE(Range::open(0, 1).contains(0.0));
  EXPECT_FALSE(Range::at_least(0).contains(std::nan("")));
  EXPECT_TRUE(Range::any().contains(std::nan("")));
  EXPECT_EQ(Range::positive().describe(), "> 0");
  EXPECT_EQ(Range::closed_open(0, 1).describe(), "[0, 1)");
  EXPECT_EQ(Range::at_most(2.5).describe(), "<= 2.5");
  EXPECT_EQ(Range::any().describe(), "any");
}

TEST(Config, DefaultsWhenEmpty) {
  demo::PpoOptions o;
  load_options(Config(), "ppo", o);
  EXPECT_EQ(o, demo::PpoOptions());
}

TEST(Config, LoadsEveryType) {
  const Config c = Config::from_string(R"(
ppo:
  lr: 1e-3
  epochs: 4
  total_steps: 2e6
  seed: 18446744073709551615
  normalize: false
  name: "007"
  layers: [32, 16, 8]
  gains:
    - 2
    - 0.25
  robots: [ant]
  target_kl: 0.02
  method: model_free
  adam:
    beta1: 0.5
    eps: 1e-6
)");
  demo::PpoOptions o;
  load_options(c, "ppo", o);
  EXPECT_DOUBLE_EQ(o.lr, 1e-3);
  EXPECT_EQ(o.epochs, 4);
  EXPECT_EQ(o.total_steps, 2000000);
  EXPECT_EQ(o.seed, 18446744073709551615ull);
  EXPECT_FALSE(o.normalize);
  EXPECT_EQ(o.name, "007");
  EXPECT_EQ(o.layers, (std::vector<int>{32, 16, 8}));
  EXPECT_EQ(o.gains, (std::vector<double>{2.0, 0.25}));
  EXPECT_EQ(o.robots, (std::vector<std::string>{"ant"}));
  ASSERT_TRUE(o.target_kl.has_value());
  EXPECT_DOUBLE_EQ(*o.target_kl, 0.02);
  EXPECT_EQ(o.method, demo::Method::kModelFree);
  EXPECT_DOUBLE_EQ(o.adam.beta1, 0.5);
  EXPECT_DOUBLE_EQ(o.adam.beta2, 0.999);  // default kept
  EXPECT_FLOAT_EQ(o.adam.eps, 1e-6f);
}

TEST(Config, NullClearsOptional) {
  demo::PpoOptions o;
  o.target_kl = 0.1;
  load_options(Config::from_string("target_kl: null\n"), "", o);
  EXPECT_FALSE(o.target_kl.has_value());
  o.target_kl = 0.1;
  load_options(Config::from_string("target_kl: ~\n"), "", o);
  EXPECT_FALSE(o.target_kl.has_value());
}

TEST(Config, UnknownKeyInNestedSectionNamesKeyFileLineAndSuggestion) {
  const fs::path p = temp_file("nested.yaml", "ppo:\n  lr: 0.1\n  adam:\n    beta1: 0.8\n    betaa2: 0.9\n");
  const Config c = Config::from_file(p);
  demo::PpoOptions o;
  const std::string msg = error_of([&] { load_options(c, "ppo", o); });
  EXPECT_CONTAINS(msg, "unknown key 'ppo.adam.betaa2'");
  EXPECT_CONTAINS(msg, p.string() + ":5:5");
  EXPECT_CONTAINS(msg, "did you mean 'beta2'?");
  EXPECT_CONTAINS(msg, "valid keys in 'ppo.adam': beta1, beta2, eps");
}

TEST(Config, UnknownTopLevelKey) {
  demo::AppOptions o;
  const std::string msg =
      error_of([&] { load_options(Config::from_string("seed: 3\nppoo:\n  lr: 1\n", "x.yaml"), "", o); });
  EXPECT_CONTAINS(msg, "unknown key 'ppoo' at x.yaml:2:1");
  EXPECT_CONTAINS(msg, "did you mean 'ppo'?");
  EXPECT_CONTAINS(msg, "valid top-level keys: seed, ppo");
}

TEST(Config, UnknownKeyWithoutPlausibleSuggestion) {
  demo::AdamOptions o;
  const std::string msg = error_of([&] { load_options(Config::from_string("zzzzzzzz: 1\n"), "", o); });
  EXPECT_CONTAINS(msg, "unknown key 'zzzzzzzz'");
  EXPECT_FALSE(contains(msg, "did you mean")) << msg;
}

TEST(Config, WrongTypesNameKeyExpectedFoundAndLine) {
  demo::PpoOptions o;
  auto msg = error_of([&] { load_options(Config::from_string("a: 1\nppo:\n  epochs: many\n", "f.yaml"), "ppo", o); });
  EXPECT_CONTAINS(msg, "ppo.epochs: expected an integer (32-bit), found \"many\" at f.yaml:3:3");
  msg = error_of([&] { load_options(Config::from_string("epochs: 2.5\n"), "", o); });
  EXPECT_CONTAINS(msg, "epochs: expected an integer");
  msg = error_of([&] { load_options(Config::from_string("epochs: 3000000000\n"), "", o); });
  EXPECT_CONTAINS(msg, "expected an integer (32-bit), found \"3000000000\"");
  msg = error_of([&] { load_options(Config::from_string("lr: \"0.1\"\n"), "", o); });
  EXPECT_CONTAINS(msg, "lr: expected a number, found string \"0.1\"");
  msg = error_of([&] { load_options(Config::from_string("normalize: yes\n"), "", o); });
  EXPECT_CONTAINS(msg, "normalize: expected a boolean (true or false), found \"yes\"");
  msg = error_of([&] { load_options(Config::from_string("layers: 5\n"), "", o); });
  EXPECT_CONTAINS(msg, "layers: expected a list of integers, found \"5\"");
  msg = error_of([&] { load_options(Config::from_string("layers: [1, x]\n"), "", o); });
  EXPECT_CONTAINS(msg, "layers[1]: expected an integer (32-bit), found \"x\"");
  msg = error_of([&] { load_options(Config::from_string("method: dina\n"), "", o); });
  EXPECT_CONTAINS(msg, "method: expected one of {model_free, dyna}, found \"dina\"");
  EXPECT_CONTAINS(msg, "did you mean 'dyna'?");
  msg = error_of([&] { load_options(Config::from_string("adam: 3\n"), "", o); });
  EXPECT_CONTAINS(msg, "expected a section (a mapping of keys) at 'adam', found \"3\"");
  msg = error_of([&] { load_options(Config::from_string("name: [a]\n"), "", o); });
  EXPECT_CONTAINS(msg, "name: expected a string, found a sequence");
  msg = error_of([&] { load_options(Config::from_string("seed: -1\n"), "", o); });
  EXPECT_CONTAINS(msg, "seed: expected a non-negative integer");
  msg = error_of([&] { load_options(Config::from_string("lr:\n"), "", o); });
  EXPECT_CONTAINS(msg, "lr: expected a number, found null");
  msg = error_of([&] { load_options(Config::from_string("adam:\n  eps: 1e60\n"), "", o); });
  EXPECT_CONTAINS(msg, "does not fit in a float");
}

TEST(Config, RangeViolationsNameFieldValueAndRange) {
  demo::PpoOptions o;
  auto msg = error_of([&] { load_options(Config::from_string("lr: -0.5\n", "r.yaml"), "", o); });
  EXPECT_CONTAINS(msg, "lr = -0.5 is out of range (must be > 0) at r.yaml:1:1");
  EXPECT_DOUBLE_EQ(o.lr, 3e-4);  // unchanged after a failed load
  msg = error_of([&] { load_options(Config::from_string("layers: [4, 0]\n"), "", o); });
  EXPECT_CONTAINS(msg, "layers[1] = 0 is out of range (must be >= 1)");
  msg = error_of([&] { load_options(Config::from_string("adam: {beta1: 1.0}\n"), "", o); });
  EXPECT_CONTAINS(msg, "adam.beta1 = 1.0 is out of range (must be [0, 1))");
  msg = error_of([&] { load_options(Config::from_string("lr: .nan\n"), "", o); });
  EXPECT_CONTAINS(msg, "lr = .nan is out of range");
}

TEST(Config, ValidateUsesSameRanges) {
  demo::PpoOptions o;
  EXPECT_NO_THROW(validate(o));
  o.adam.beta2 = 2.0;
  const std::string msg = error_of([&] { validate(o, "ppo"); });
  EXPECT_CONTAINS(msg, "ppo.adam.beta2 = 2.0 is out of range (must be [0, 1))");
  o = demo::PpoOptions();
  o.method = static_cast<demo::Method>(7);
  EXPECT_CONTAINS(error_of([&] { validate(o); }), "method holds an enum value missing");
  // A bad default is reported on load as well, as a default.
  o = demo::PpoOptions();
  o.epochs = 0;
  EXPECT_CONTAINS(error_of([&] { load_options(Config(), "", o); }),
                  "epochs = 0 is out of range (must be >= 1) (the built-in default)");
}

TEST(Config, BadYamlSyntaxNamesFileAndLine) {
  const fs::path p = temp_file("bad.yaml", "ppo:\n  lr: 0.1\n  layers: [1, 2\n  epochs: 3\n");
  const std::string msg = error_of([&] { Config::from_file(p); });
  EXPECT_CONTAINS(msg, "YAML syntax error at " + p.string() + ":");
  const std::string msg2 = error_of([&] { Config::from_string("a: 1\n b: 2\n  c: [\n", "s.yaml"); });
  EXPECT_CONTAINS(msg2, "YAML syntax error at s.yaml:");
}

TEST(Config, DuplicateKeysAndNonMappingRootAreErrors) {
  auto msg = error_of([&] { Config::from_string("a: 1\nb: 2\na: 3\n", "d.yaml"); });
  EXPECT_CONTAINS(msg, "duplicate key 'a' at d.yaml:3:1 (first defined at d.yaml:1:1)");
  msg = error_of([&] { Config::from_string("- 1\n- 2\n", "l.yaml"); });
  EXPECT_CONTAINS(msg, "expected a mapping of keys at the top of l.yaml, found a sequence");
  EXPECT_NO_THROW(Config::from_string(""));
  EXPECT_NO_THROW(Config::from_string("# only a comment\n"));
}

TEST(Config, MissingFileIsIoError) {
  EXPECT_THROW(Config::from_file("/nonexistent/selfmodel.yaml"), IoError);
}

TEST(Config, OverridesPrecedenceAndProvenance) {
  const fs::path p = temp_file("base.yaml", "seed: 5\nppo:\n  lr: 0.1\n  epochs: 2\n");
  Config c = Config::from_file_and_overrides(
      p, {"ppo.lr=0.2", "ppo.adam.beta1=0.7", "ppo.lr=0.3", "ppo.layers=[8, 8, 8]", "seed=9"});
  demo::AppOptions o;
  load_options(c, "", o);
  EXPECT_DOUBLE_EQ(o.ppo.lr, 0.3);  // later --set wins
  EXPECT_EQ(o.ppo.epochs, 2);        // file value kept
  EXPECT_DOUBLE_EQ(o.ppo.adam.beta1, 0.7);
  EXPECT_EQ(o.ppo.layers, (std::vector<int>{8, 8, 8}));
  EXPECT_EQ(o.seed, 9u);
  EXPECT_EQ(c.origin("ppo.lr").describe(), "--set ppo.lr=0.3");
  EXPECT_EQ(c.origin("ppo.epochs").describe(), p.string() + ":4:3");
  EXPECT_EQ(c.origin("ppo.epochs").line, 4);
  EXPECT_EQ(c.keys("ppo"), (std::vector<std::string>{"lr", "epochs", "adam", "layers"}));
  EXPECT_EQ(c.scalar("ppo.lr"), "0.3");
  // A type error from an override names the override.
  c.set("ppo.epochs=lots");
  EXPECT_CONTAINS(error_of([&] { load_options(c, "", o); }),
                  "ppo.epochs: expected an integer (32-bit), found \"lots\" at --set ppo.epochs=lots");
  // An unknown key from an override names it too.
  Config c2;
  c2.set("ppo.adam.gamma=1");
  EXPECT_CONTAINS(error_of([&] { load_options(c2, "", o); }),
                  "unknown key 'ppo.adam.gamma' at --set ppo.adam.gamma=1");
}

TEST(Config, BadOverrides) {
  Config c = Config::from_string("ppo:\n  lr: 0.1\n");
  EXPECT_CONTAINS(error_of([&] { c.set("ppo.lr"); }), "no '='");
  EXPECT_CONTAINS(error_of([&] { c.set("=3"); }), "empty key");
  EXPECT_CONTAINS(error_of([&] { c.set("ppo..lr=3"); }), "key part '' is invalid");
  EXPECT_CONTAINS(error_of([&] { c.set("ppo.lr.x=3"); }), "'ppo.lr' is not a section");
  EXPECT_CONTAINS(error_of([&] { c.set("ppo.layers=[1, 2"); }), "value is not valid YAML");
  // Empty value is null; an override may replace a section by a value and vice versa.
  c.set("ppo.target_kl=");
  demo::PpoOptions o;
  o.target_kl = 1.0;
  load_options(c, "ppo", o);
  EXPECT_FALSE(o.target_kl.has_value());
}

TEST(Config, CheckKeys) {
  const Config c = Config::from_string("ppo: {}\nmodle: {}\n", "k.yaml");
  EXPECT_NO_THROW(c.check_keys("", {"ppo", "modle"}));
  EXPECT_CONTAINS(error_of([&] { c.check_keys("", {"ppo", "model"}); }),
                  "unknown key 'modle' at k.yaml:2:1; did you mean 'model'?");
}

TEST(Config, ResolvedYamlRoundTripsExactly) {
  demo::AppOptions o;
  o.seed = 12345678901234567ull;
  o.ppo.lr = 0.1 + 0.2;  // not exactly representable in short decimal
  o.ppo.gains = {1.0 / 3.0, 1e-300, 0.0, 2.5e10};
  o.ppo.name = "a \"quoted\" name: with #hash, \\ and\nnewline";
  o.ppo.robots = {"", "null", "true", "x y"};
  o.ppo.layers = {};
  o.ppo.target_kl = 0.015;
  o.ppo.method = demo::Method::kModelFree;
  o.ppo.adam.eps = 1.17549435e-38f;
  o.ppo.total_steps = -0 + 7;
  const std::string yaml = to_yaml(o);
  demo::AppOptions back;
  back.ppo.layers = {1};
  load_options(Config::from_string(yaml, "resolved.yaml"), "", back);
  EXPECT_EQ(back.seed, o.seed);
  EXPECT_EQ(back.ppo, o.ppo) << yaml;
  // Defaults and docs are present.
  EXPECT_CONTAINS(yaml, "# Adam learning rate (range: > 0)\n  lr: ");
  EXPECT_CONTAINS(yaml, "# how the policy is trained (one of: model_free, dyna)\n  method: model_free\n");
  EXPECT_CONTAINS(yaml, "  adam:\n");
  EXPECT_CONTAINS(yaml, "    beta2: 0.999\n");
  EXPECT_CONTAINS(yaml, "target_kl: 0.015\n");
}

TEST(Config, ToYamlUnderSectionPathRoundTrips) {
  demo::PpoOptions o;
  o.target_kl.reset();
  o.adam.beta1 = 0.25;
  const std::string yaml = to_yaml(o, "exp.ppo");
  EXPECT_EQ(yaml.rfind("exp:\n  ppo:\n", 0), 0u) << yaml;
  EXPECT_CONTAINS(yaml, "    target_kl: null\n");
  demo::PpoOptions back;
  back.target_kl = 3.0;
  load_options(Config::from_string(yaml), "exp.ppo", back);
  EXPECT_EQ(back, o);
}

TEST(Config, ToJson) {
  demo::AppOptions o;
  o.ppo.gains = {1.0, INFINITY};
  const nlohmann::json j = to_json(o);
  EXPECT_EQ(j["seed"], 1);
  EXPECT_EQ(j["ppo"]["method"], "dyna");
  EXPECT_EQ(j["ppo"]["layers"], nlohmann::json::array({64, 64}));
  EXPECT_EQ(j["ppo"]["gains"][1], "inf");
  EXPECT_TRUE(j["ppo"]["target_kl"].is_null());
  EXPECT_DOUBLE_EQ(j["ppo"]["adam"]["beta2"].get<double>(), 0.999);
}

TEST(Config, EntriesAndDump) {
  Config c = Config::from_string("a: 1\nb:\n  c: [1, 2]\n  d: \"x\"\n", "e.yaml");
  c.set("b.e=true");
  const auto e = c.entries();
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[1].path, "b.c");
  EXPECT_EQ(e[1].value, "[1, 2]");
  EXPECT_EQ(e[1].origin.describe(), "e.yaml:3:3");
  EXPECT_EQ(e[2].value, "\"x\"");
  EXPECT_EQ(e[3].origin.describe(), "--set b.e=true");
  const Config back = Config::from_string(c.dump());
  EXPECT_EQ(back.scalar("b.e"), "true");
  EXPECT_EQ(back.keys("b").size(), 3u);
}

TEST(Config, EnumHelpers) {
  EXPECT_EQ(enum_to_string(demo::Method::kDyna), "dyna");
  EXPECT_EQ(enum_from_string<demo::Method>("model_free"), demo::Method::kModelFree);
  EXPECT_CONTAINS(error_of([] { enum_from_string<demo::Method>("x"); }),
                  "expected one of {model_free, dyna}, found 'x'");
}

TEST(Config, EditDistance) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("same", "same"), 0u);
}

TEST(Config, CopyIsDeep) {
  Config a = Config::from_string("x: 1\n");
  Config b = a;
  b.set("x=2");
  EXPECT_EQ(a.scalar("x"), "1");
  EXPECT_EQ(b.scalar("x"), "2");
}

namespace {
struct Twice {
  int a = 1, b = 2;
  template <class V>
  void visit(V& v) {
    v("a", a, "first");
    v("a", b, "oops");
  }
};
}  // namespace

TEST(Config, KeyDeclaredTwiceIsReported) {
  Twice t;
  EXPECT_CONTAINS(error_of([&] { load_options(Config(), "s", t); }),
                  "option struct declares key 's.a' twice");
}

namespace {
// A field that was a string and a list of strings once, now enums written as the strings were.
struct Arms {
  demo::Method method = demo::Method::kDyna;
  std::vector<demo::Method> methods{demo::Method::kDyna, demo::Method::kModelFree};
  std::vector<demo::Method> bare{demo::Method::kModelFree};
  template <class V>
  void visit(V& v) {
    v("method", method, "how", EnumStyle::kQuoted);
    v("methods", methods, "which arms", EnumStyle::kQuoted);
    v("bare", bare, "bare arms");
  }
};
// The same keys as strings: the old form, whose YAML the enums must reproduce byte for byte.
struct ArmsAsStrings {
  std::string method = "dyna";
  std::vector<std::string> methods{"dyna", "model_free"};
  template <class V>
  void visit(V& v) {
    v("method", method, "how");
    v("methods", methods, "which arms");
  }
};
}  // namespace

TEST(Config, QuotedEnumsWriteTheirStringFormByteForByte) {
  Arms a;
  ArmsAsStrings s;
  const std::string yaml = to_yaml(a);
  const std::string strings = to_yaml(s);
  EXPECT_EQ(yaml.substr(0, strings.size()), strings);
  EXPECT_EQ(yaml.substr(strings.size()), "# bare arms (each one of: model_free, dyna)\nbare: [model_free]\n");
  EXPECT_EQ(to_json(a)["methods"], nlohmann::json::array({"dyna", "model_free"}));
  Arms back;
  back.methods.clear();
  back.bare.clear();
  load_options(Config::from_string(yaml), "", back);
  EXPECT_EQ(back.method, a.method);
  EXPECT_EQ(back.methods, a.methods);
  EXPECT_EQ(back.bare, a.bare);
  // Unquoted names load too, and an empty list is a list.
  load_options(Config::from_string("methods: [model_free]\nbare: []\n"), "", back);
  EXPECT_EQ(back.methods, std::vector<demo::Method>{demo::Method::kModelFree});
  EXPECT_TRUE(back.bare.empty());
}

TEST(Config, BadEnumListNamesKeyValidNamesAndWhatWasFound) {
  Arms a;
  EXPECT_CONTAINS(error_of([&] { load_options(Config::from_string("methods: [dyna, oracle]\n", "x.yaml"), "", a); }),
                  "methods[1]: expected one of {model_free, dyna}, found \"oracle\" at x.yaml:1");
  EXPECT_CONTAINS(error_of([&] { load_options(Config::from_string("methods: [dyna, dyan]\n"), "", a); }),
                  "did you mean 'dyna'?");
  EXPECT_CONTAINS(error_of([&] { load_options(Config::from_string("methods: dyna\n", "x.yaml"), "", a); }),
                  "methods: expected a list of names, each one of {model_free, dyna}, found \"dyna\" at x.yaml:1");
  EXPECT_CONTAINS(error_of([&] { load_options(Config::from_string("method: [dyna]\n", "x.yaml"), "", a); }),
                  "method: expected one of {model_free, dyna}, found");
  EXPECT_EQ(a.methods, (std::vector<demo::Method>{demo::Method::kDyna, demo::Method::kModelFree}));  // unchanged
  // A value outside the table (a bad cast) is refused by validate and written as null.
  a.methods.push_back(static_cast<demo::Method>(5));
  EXPECT_CONTAINS(error_of([&] { selfmodel::validate(a, "arms"); }),
                  "arms.methods[2] holds an enum value missing from its name table (valid: model_free, dyna)");
  EXPECT_TRUE(to_json(a)["methods"][2].is_null());
}
