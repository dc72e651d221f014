#include "framework/core/yaml_archive.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/core/config_round_trip.h"

namespace rpd::core {
namespace {

using ::testing::HasSubstr;

struct SegmenterConfig {
  std::string kind = "tdnn";
  double zero_threshold = 0.001;
  std::vector<int> hidden = {9, 10};
  template <class A>
  void Serialize(A* a) {
    a->Visit("kind", &kind, OneOf{{"tdnn", "foa"}}, Doc{"segmenter variant"});
    a->Visit("zero_threshold", &zero_threshold, Range{0.0, 0.1}, Doc{"metres"});
    a->Visit("hidden", &hidden, Range{1, 100});
  }
  bool operator==(const SegmenterConfig&) const = default;
};

struct ExperimentConfig {
  std::string name;
  std::uint64_t seed = 1;
  bool verbose = false;
  std::int64_t trials = 3;
  SegmenterConfig segmenter;
  std::optional<int> jobs;
  std::map<std::string, double> weights;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> points;
  Distribution speed = Distribution::Constant(0.1);
  std::vector<SegmenterConfig> variants;
  template <class A>
  void Serialize(A* a) {
    a->Visit("name", &name, Required{});
    a->Visit("seed", &seed);
    a->Visit("verbose", &verbose);
    a->Visit("trials", &trials, Range{1, 1000});
    a->Visit("segmenter", &segmenter);
    a->Visit("jobs", &jobs);
    a->Visit("weights", &weights);
    a->Visit("origin", &origin);
    a->Visit("points", &points);
    a->Visit("speed", &speed, Range{0.0, 2.0});
    a->Visit("variants", &variants);
    if (a->reading() && verbose && trials > 100) a->Fail("trials", "expected <= 100 when verbose");
  }
  bool operator==(const ExperimentConfig&) const = default;
};

struct FreeDistribution {
  Distribution d;
  template <class A>
  void Serialize(A* a) {
    a->Visit("d", &d);
  }
};

std::string ErrorOf(const std::string& text) {
  try {
    LoadYamlString<ExperimentConfig>(text, "experiment.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(YamlArchiveTest, ReadsEveryFieldType) {
  const auto c = LoadYamlString<ExperimentConfig>(R"(
name: paper
seed: 18446744073709551615
verbose: true
trials: 7
segmenter: {kind: foa, zero_threshold: 0.002}
jobs: 4
weights: {a: 1.5, b: -2}
origin: [0.1, 0.2, 0.3]
points:
  - [1, 2, 3]
speed: !Uniform {min: 0.05, max: 0.2}
variants:
  - kind: tdnn
    hidden: [3]
)",
                                                  "experiment.yaml");
  EXPECT_EQ(c.name, "paper");
  EXPECT_EQ(c.seed, 18446744073709551615ULL);
  EXPECT_TRUE(c.verbose);
  EXPECT_EQ(c.trials, 7);
  EXPECT_EQ(c.segmenter.kind, "foa");
  EXPECT_DOUBLE_EQ(c.segmenter.zero_threshold, 0.002);
  EXPECT_EQ(c.segmenter.hidden, (std::vector<int>{9, 10}));  // default kept
  EXPECT_EQ(c.jobs, 4);
  EXPECT_DOUBLE_EQ(c.weights.at("b"), -2.0);
  EXPECT_EQ(c.origin, Eigen::Vector3d(0.1, 0.2, 0.3));
  ASSERT_EQ(c.points.size(), 1u);
  EXPECT_EQ(c.speed, Distribution::Uniform(0.05, 0.2));
  ASSERT_EQ(c.variants.size(), 1u);
  EXPECT_EQ(c.variants[0].hidden, std::vector<int>{3});
}

TEST(YamlArchiveTest, AbsentKeysKeepDefaults) {
  const auto c = LoadYamlString<ExperimentConfig>("name: x\n");
  EXPECT_EQ(c.segmenter, SegmenterConfig{});
  EXPECT_FALSE(c.jobs.has_value());
  EXPECT_EQ(c.speed, Distribution::Constant(0.1));
}

TEST(YamlArchiveTest, RoundTripsEveryType) {
  ExperimentConfig c;
  c.name = "round: trip";  // needs quoting
  c.seed = 123456789012345ULL;
  c.verbose = true;
  c.trials = 5;
  c.segmenter.kind = "foa";
  c.segmenter.zero_threshold = (0.1 + 0.2) / 7;  // not a short decimal
  c.jobs = 2;
  c.weights = {{"x", 1e-300}, {"y", -0.5}};
  c.origin = Eigen::Vector3d(1.0 / 3.0, -2.5, 1e10);
  c.points = {Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(-1, 0, 0.125)};
  c.speed = Distribution::TruncatedGaussian(0.1, 0.02, 0.0, 0.5);
  c.variants = {SegmenterConfig{}, SegmenterConfig{"foa", 0.0, {}}};
  const std::string text = SaveYamlString(c);
  const auto back = LoadYamlString<ExperimentConfig>(text);
  EXPECT_EQ(back, c) << text;
  EXPECT_EQ(SaveYamlString(back), text);
  for (const auto& d :
       {Distribution::Constant(2), Distribution::Uniform(-1, 1), Distribution::Gaussian(0, 0.5)}) {
    FreeDistribution f{d};
    EXPECT_EQ(LoadYamlString<FreeDistribution>(SaveYamlString(f)).d, d);
  }
}

TEST(YamlArchiveTest, RoundTripHelperNamesTheFieldsLeftAtTheirDefaults) {
  ExperimentConfig c;
  c.name = "x";
  c.trials = 4;
  c.segmenter.kind = "foa";
  c.jobs = 3;
  const ExperimentConfig defaults;
  EXPECT_EQ(
      test::FieldsAtDefault(c, defaults),
      (std::vector<std::string>{"seed", "verbose", "segmenter.zero_threshold", "segmenter.hidden",
                                "weights", "origin", "points", "speed", "variants"}));
  ExperimentConfig all = c;
  all.seed = 2;
  all.verbose = true;
  all.segmenter.zero_threshold = 0.05;
  all.segmenter.hidden = {1};
  all.weights = {{"w", 1.0}};
  all.origin = Eigen::Vector3d(0, 0, 1);
  all.points = {Eigen::Vector3d::Ones()};
  all.speed = Distribution::Uniform(0.0, 1.0);
  all.variants = {SegmenterConfig{}};
  EXPECT_EQ(test::FieldsAtDefault(all, defaults), std::vector<std::string>{});
  test::ExpectFullRoundTrip(all);
}

TEST(YamlArchiveTest, WritesTheSeedsNotation) {
  SegmenterConfig s;
  EXPECT_EQ(SaveYamlString(s), "kind: tdnn\nzero_threshold: 0.001\nhidden: [9, 10]\n");
}

TEST(YamlArchiveTest, UnknownKey) {
  EXPECT_EQ(ErrorOf("name: x\nsegmenter:\n  kidn: foa\n"),
            "experiment.yaml:3:3: segmenter.kidn: unknown key; expected one of [kind, "
            "zero_threshold, hidden]");
}

TEST(YamlArchiveTest, NotOneOfTheChoices) {
  EXPECT_EQ(ErrorOf("name: x\nsegmenter:\n  kind: tdn\n"),
            "experiment.yaml:3:9: segmenter.kind: expected one of [tdnn, foa]; got 'tdn'");
}

TEST(YamlArchiveTest, WrongTypes) {
  EXPECT_EQ(ErrorOf("name: x\ntrials: many\n"),
            "experiment.yaml:2:9: trials: expected an integer; got 'many'");
  EXPECT_EQ(ErrorOf("name: x\ntrials: 2.5\n"),
            "experiment.yaml:2:9: trials: expected an integer; got '2.5'");
  EXPECT_EQ(ErrorOf("name: x\nverbose: yes\n"),
            "experiment.yaml:2:10: verbose: expected true or false; got 'yes'");
  EXPECT_EQ(ErrorOf("name: x\norigin: [1, 2]\n"),
            "experiment.yaml:2:9: origin: expected 3 numbers; got 2");
  EXPECT_EQ(ErrorOf("name: x\npoints: [[1, 2, z]]\n"),
            "experiment.yaml:2:17: points[0][2]: expected a number; got 'z'");
  EXPECT_EQ(ErrorOf("name: [a, b]\n"),
            "experiment.yaml:1:7: name: expected a string; got a sequence");
  EXPECT_EQ(ErrorOf("name: x\nsegmenter: 3\n"),
            "experiment.yaml:2:12: segmenter: expected a map; got '3'");
  EXPECT_EQ(ErrorOf("name: x\nseed: -1\n"),
            "experiment.yaml:2:7: seed: expected a non-negative integer; got '-1'");
  EXPECT_EQ(
      ErrorOf("name: x\ntrials: 99999999999999999999\n"),
      "experiment.yaml:2:9: trials: expected an integer in range; got '99999999999999999999'");
  EXPECT_EQ(ErrorOf("name: x\nsegmenter: {zero_threshold: .nan}\n"),
            "experiment.yaml:2:29: segmenter.zero_threshold: expected a number; got '.nan'");
}

TEST(YamlArchiveTest, OutOfRange) {
  EXPECT_EQ(ErrorOf("name: x\ntrials: 0\n"),
            "experiment.yaml:2:9: trials: expected a value in [1, 1000]; got 0");
  EXPECT_EQ(ErrorOf("name: x\nsegmenter: {hidden: [3, 500]}\n"),
            "experiment.yaml:2:25: segmenter.hidden[1]: expected a value in [1, 100]; got 500");
  EXPECT_EQ(ErrorOf("name: x\nspeed: !Gaussian {mean: 1, stddev: 1}\n"),
            "experiment.yaml:2:8: speed: expected values in [0, 2]; got !Gaussian {mean: 1, "
            "stddev: 1} (range [-inf, inf])");
}

TEST(YamlArchiveTest, MissingRequiredKey) {
  EXPECT_EQ(ErrorOf("trials: 2\n"), "experiment.yaml:1:1: name: required key is missing");
}

TEST(YamlArchiveTest, DuplicateKey) {
  EXPECT_EQ(ErrorOf("name: x\ntrials: 2\ntrials: 3\n"),
            "experiment.yaml:3:1: trials: duplicate key");
  EXPECT_EQ(ErrorOf("name: x\nweights: {a: 1, a: 2}\n"),
            "experiment.yaml:2:17: weights.a: duplicate key");
}

TEST(YamlArchiveTest, SemanticFailFromSerialize) {
  EXPECT_EQ(ErrorOf("name: x\nverbose: true\ntrials: 200\n"),
            "experiment.yaml:3:9: trials: expected <= 100 when verbose");
}

TEST(YamlArchiveTest, DistributionErrors) {
  EXPECT_EQ(ErrorOf("name: x\nspeed: !Uniform {min: 0.1}\n"),
            "experiment.yaml:2:8: speed.max: required key is missing");
  EXPECT_EQ(ErrorOf("name: x\nspeed: !Uniform {min: 0.3, max: 0.1}\n"),
            "experiment.yaml:2:8: speed: !Uniform: expected min <= max; got min 0.3 and max 0.1");
  EXPECT_EQ(ErrorOf("name: x\nspeed: !Uniform {min: 0.1, max: 0.2, mean: 1}\n"),
            "experiment.yaml:2:8: speed.mean: unknown key for !Uniform");
  EXPECT_EQ(ErrorOf("name: x\nspeed: !Beta {a: 1}\n"),
            "experiment.yaml:2:8: speed: expected a number or one of [!Uniform {min, max}, "
            "!Gaussian {mean, stddev}, !TruncatedGaussian {mean, stddev, min, max}]; got !Beta a "
            "map");
  EXPECT_EQ(ErrorOf("name: x\nspeed: !Gaussian {mean: 0.1, stdev: 1}\n"),
            "experiment.yaml:2:30: speed.stdev: unknown key; expected one of [min, max, mean, "
            "stddev]");
}

TEST(YamlArchiveTest, SyntaxErrorIsAParseErrorWithPosition) {
  try {
    LoadYamlString<ExperimentConfig>("name: x\nsegmenter: {kind: tdnn\n", "experiment.yaml");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_THAT(e.what(), HasSubstr("experiment.yaml:3:1: YAML syntax error:"));
  }
}

// yaml-cpp stops at a NUL byte: the rest of the file would be dropped silently (a fuzz finding,
// tests/fuzz/regressions/experiment_config/nul_byte_after_a_comment)
TEST(YamlArchiveTest, NulByteIsAParseErrorWithPosition) {
  const std::string text = std::string("# c\nname: x\nsee") + '\0' + "d: 9\n";
  try {
    LoadYamlString<ExperimentConfig>(text, "experiment.yaml");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_STREQ(e.what(), "experiment.yaml:3:4: expected YAML text; got a NUL byte");
  }
}

// a %TAG or %YAML directive needs the document start after it; without one yaml-cpp read an
// empty document, refused without a position (fuzz finding,
// tests/fuzz/regressions/experiment_config/directive_without_document_start)
TEST(YamlArchiveTest, ADirectiveNeedsTheDocumentStart) {
  const auto error = [](const std::string& text) -> std::string {
    try {
      LoadYamlString<ExperimentConfig>(text, "experiment.yaml");
    } catch (const ParseError& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_EQ(error("%TAG !e! tag:example.com,2000:\n# c\n"),
            "experiment.yaml:1:1: expected the document start '---' after this directive; got "
            "the end of the file");
  EXPECT_EQ(error("%YAML 1.2\n\nname: x\n"),
            "experiment.yaml:3:1: expected the document start '---' after the directive on line "
            "1; got 'name: x'");
  EXPECT_EQ(LoadYamlString<ExperimentConfig>("%YAML 1.2\n# c\n---\nname: x\n", "e.yaml").name, "x");
}

TEST(YamlArchiveTest, MissingFileIsAnIoError) {
  EXPECT_THROW(LoadYamlFile<ExperimentConfig>("/nonexistent/x.yaml"), IoError);
}

TEST(YamlArchiveTest, SaveAndLoadFile) {
  const std::string path = testing::TempDir() + "/rpd_yaml_archive_test.yaml";
  ExperimentConfig c;
  c.name = "file";
  SaveYamlFile(c, path);
  EXPECT_EQ(LoadYamlFile<ExperimentConfig>(path), c);
}

TEST(YamlArchiveTest, DescribeConfigListsEveryField) {
  const auto fields = DescribeConfig<ExperimentConfig>();
  const auto find = [&](const std::string& path) -> const FieldDescription& {
    for (const auto& f : fields) {
      if (f.path == path) return f;
    }
    throw std::runtime_error("no field " + path);
  };
  EXPECT_TRUE(find("name").required);
  EXPECT_EQ(find("segmenter.kind").constraint, "one of [tdnn, foa]");
  EXPECT_EQ(find("segmenter.kind").doc, "segmenter variant");
  EXPECT_EQ(find("segmenter.kind").default_value, "tdnn");
  EXPECT_EQ(find("segmenter.hidden").type, "list of integer");
  EXPECT_EQ(find("trials").constraint, "in [1, 1000]");
  EXPECT_EQ(find("origin").type, "3 numbers");
  EXPECT_EQ(find("speed").default_value, "0.1");
  EXPECT_EQ(find("jobs").type, "optional integer");
}

}  // namespace
}  // namespace rpd::core
