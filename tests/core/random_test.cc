#include "framework/core/random.h"

#include <cmath>
#include <cstdlib>
#include <iterator>
#include <numeric>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "framework/core/distribution.h"
#include "framework/core/yaml_archive.h"

namespace rpd::core {
namespace {

// The golden values below were computed by an independent Python implementation of xoshiro256**,
// SplitMix64 and FNV-1a (the algorithms' published definitions); a change of algorithm, seeding
// or stream derivation fails here.

TEST(RandomGeneratorTest, MatchesReferenceVectorFromRawState) {
  // the published first output of xoshiro256** for state {1, 2, 3, 4} is 11520
  auto g = RandomGenerator::FromState({1, 2, 3, 4});
  EXPECT_EQ(g(), 0x2d00u);
  EXPECT_EQ(g(), 0x0u);
  EXPECT_EQ(g(), 0x5a007080u);
  EXPECT_EQ(g(), 0x10e0000000009d80u);
}

TEST(RandomGeneratorTest, SplitMix64SeedingGoldenValues) {
  EXPECT_EQ(SplitMix64Mix(0x9e3779b97f4a7c15ULL), 0xe220a8397b1dcdafULL);
  RandomGenerator g0(0);
  EXPECT_EQ(g0(), 0x99ec5f36cb75f2b4ULL);
  EXPECT_EQ(g0(), 0xbf6e1f784956452aULL);
  EXPECT_EQ(g0(), 0x1a5f849d4933e6e0ULL);
  EXPECT_EQ(g0(), 0x6aa594f1262d2d2cULL);
  RandomGenerator g42(42);
  EXPECT_EQ(g42(), 0x15780b2e0c2ec716ULL);
  EXPECT_EQ(g42(), 0x6104d9866d113a7eULL);
  EXPECT_EQ(g42(), 0xae17533239e499a1ULL);
  EXPECT_EQ(g42(), 0xecb8ad4703b360a1ULL);
}

TEST(RandomGeneratorTest, StreamDerivationGoldenValues) {
  EXPECT_EQ(DeriveSeed(42, "trial/3", "demo"), 0x46edfc1bccaf8cc6ULL);
  EXPECT_EQ(DeriveSeed(0, "", ""), 0xffb6eec3623eee72ULL);
  auto g = DeriveStream(42, "trial/3", "demo");
  EXPECT_EQ(g(), 0x2ccca367a2844b38ULL);
}

TEST(RandomGeneratorTest, Uniform01GoldenValues) {
  RandomGenerator g(7);
  EXPECT_DOUBLE_EQ(Uniform01(g), 0.7005764821796896);
  EXPECT_DOUBLE_EQ(Uniform01(g), 0.2787512294737843);
  EXPECT_DOUBLE_EQ(Uniform01(g), 0.8396274618764198);
}

// Golden values of every distribution (printed at %.17g). They were computed by an independent
// Python port (tests/core/random_golden_values.py) of the documented algorithms (xoshiro256**,
// SplitMix64 seeding, Box-Muller, Robert 1995, rejection for UniformInt, the cumulative search of
// Categorical, Fisher-Yates from the back); Python's math.log/cos/exp/sqrt are the same C library
// functions, so the values agree bit for bit. A change of algorithm, of the number of draws per
// value or of their order fails here.

TEST(DistributionGoldenTest, NormalIsBoxMullerOfTwoUniform01Draws) {
  RandomGenerator g(7);
  EXPECT_EQ(Normal(g, 0.0, 1.0), -0.27902399102519809);
  EXPECT_EQ(Normal(g, 0.0, 1.0), 1.8997685786889567);
  EXPECT_EQ(Normal(g, 0.0, 1.0), 2.1363060147322011);
  EXPECT_EQ(Normal(g, 0.0, 1.0), 0.28052213563404332);
  RandomGenerator h(7);
  EXPECT_EQ(Normal(h, 2.0, 3.0), 1.1629280269244058);
  EXPECT_EQ(Normal(h, 2.0, 3.0), 7.6993057360668704);

  // recomputed here from the first two Uniform01 values of seed 7 (pinned above):
  // u1 = 1 - U (in (0, 1]), u2 = U', z = sqrt(-2 ln u1) cos(2 pi u2)
  const double u1 = 1.0 - 0.7005764821796896, u2 = 0.2787512294737843;
  const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  EXPECT_NEAR(z, -0.27902399102519809, 1e-15);
  EXPECT_NEAR(2.0 + 3.0 * z, 1.1629280269244058, 1e-14);
}

TEST(DistributionGoldenTest, TruncatedNormalInEachProposalRegime) {
  struct Case {
    double mu, sigma, lo, hi;
    double first[3];
  };
  const Case cases[] = {
      // wide interval around the mean: normal proposals
      {0, 1, -3, 3, {0.60673510977836886, -0.70385049834329805, -0.14716329073783724}},
      // narrow interval around the mean: uniform proposals
      {0, 1, -0.5, 0.5, {-0.27672578338276699, -0.25473927513829842, -0.41474802452978576}},
      // upper tail: translated-exponential proposals
      {0, 1, 2.0, INFINITY, {2.1046584742881365, 2.1165526218151278, 2.0369091765731993}},
      // lower tail (mirrored)
      {1, 2, -9, -3, {-3.2093169485762729, -3.2331052436302556, -3.0738183531463985}},
      // narrow interval in the tail: uniform proposals
      {1, 2, 9.0, 9.5, {9.1116371083086172, 9.1226303624308507, 9.0426259877351072}},
  };
  for (const Case& c : cases) {
    RandomGenerator g(11);
    for (double expected : c.first) {
      EXPECT_EQ(TruncatedNormal(g, c.mu, c.sigma, c.lo, c.hi), expected) << c.lo << " " << c.hi;
    }
  }
}

TEST(DistributionGoldenTest, BernoulliCategoricalUniformIntExponentialShuffle) {
  RandomGenerator b(13);
  std::vector<bool> heads;
  for (int i = 0; i < 10; ++i) heads.push_back(Bernoulli(b, 0.3));
  EXPECT_EQ(heads,
            (std::vector<bool>{true, false, false, true, false, false, true, false, false, false}));

  RandomGenerator c(17);
  std::vector<std::size_t> picks;
  for (int i = 0; i < 10; ++i) picks.push_back(Categorical(c, {1.0, 0.0, 3.0, 0.5}));
  EXPECT_EQ(picks, (std::vector<std::size_t>{2, 2, 3, 3, 2, 3, 2, 2, 2, 2}));

  RandomGenerator u(19);
  std::vector<std::int64_t> ints;
  for (int i = 0; i < 10; ++i) ints.push_back(UniformInt(u, -3, 3));
  EXPECT_EQ(ints, (std::vector<std::int64_t>{-1, -3, 2, -3, -2, -2, 1, 2, -1, 3}));
  RandomGenerator v(19);  // a range that is not a power of two, near 2^62
  EXPECT_EQ(UniformInt(v, 0, (std::int64_t{1} << 62) + 12345), 4302733760560867189);
  EXPECT_EQ(UniformInt(v, 0, (std::int64_t{1} << 62) + 12345), 2565519535601637585);
  EXPECT_EQ(UniformInt(v, 0, (std::int64_t{1} << 62) + 12345), 1969216315591599870);

  RandomGenerator e(31);
  EXPECT_EQ(Exponential(e, 4.0), 0.30838199207476319);
  EXPECT_EQ(Exponential(e, 4.0), 0.18352869482269718);
  EXPECT_EQ(Exponential(e, 4.0), 0.16784465903341242);

  RandomGenerator s(23);
  std::vector<int> items(10);
  std::iota(items.begin(), items.end(), 0);
  Shuffle(s, items);
  EXPECT_EQ(items, (std::vector<int>{7, 3, 4, 0, 6, 8, 9, 5, 2, 1}));
}

struct OneDistribution {
  Distribution d;
  template <class A>
  void Serialize(A* a) {
    a->Visit("d", &d);
  }
};

TEST(DistributionGoldenTest, DistributionsReadFromConfigsSample) {
  const auto draw = [](const std::string& yaml) {
    const Distribution d = LoadYamlString<OneDistribution>(yaml).d;
    RandomGenerator g(29);
    return std::vector<double>{d.Sample(g), d.Sample(g), d.Sample(g)};
  };
  EXPECT_EQ(draw("d: !Uniform {min: 0.2, max: 0.8}"),
            (std::vector<double>{0.6257639878265624, 0.27392052233896141, 0.68322141978129047}));
  EXPECT_EQ(draw("d: !Gaussian {mean: 0.5, stddev: 0.1}"),
            (std::vector<double>{0.61244876044796159, 0.36802304294169375, 0.3582783644456678}));
  EXPECT_EQ(draw("d: !TruncatedGaussian {mean: 0.5, stddev: 0.1, min: 0.4, max: 0.9}"),
            (std::vector<double>{0.61244876044796159, 0.40857874149841339, 0.70492559266143084}));
  EXPECT_EQ(draw("d: 0.25"), (std::vector<double>{0.25, 0.25, 0.25}));
  // a constant draws nothing: the generator is where it was
  RandomGenerator g(29), untouched(29);
  Distribution::Constant(1.0).Sample(g);
  EXPECT_EQ(g(), untouched());
}

TEST(RandomGeneratorTest, StreamsDependOnEveryPartOfTheirName) {
  std::set<std::uint64_t> seeds;
  for (std::uint64_t seed : {0ULL, 1ULL, 42ULL}) {
    for (const char* key : {"", "trial/0", "trial/1", "cell/0/trial/0"}) {
      for (const char* stream : {"", "demo", "oracle", "worlds"}) {
        seeds.insert(DeriveSeed(seed, key, stream));
      }
    }
  }
  EXPECT_EQ(seeds.size(), 3u * 4u * 4u);
  // the separator keeps ("ab", "c") apart from ("a", "bc")
  EXPECT_NE(DeriveSeed(1, "ab", "c"), DeriveSeed(1, "a", "bc"));
}

TEST(RandomGeneratorTest, DerivedStreamsAreUncorrelated) {
  auto a = DeriveStream(5, "trial/0", "demo");
  auto b = DeriveStream(5, "trial/1", "demo");
  const int n = 20000;
  double sa = 0, sb = 0, sab = 0, saa = 0, sbb = 0;
  for (int i = 0; i < n; ++i) {
    const double x = Uniform01(a) - 0.5, y = Uniform01(b) - 0.5;
    sa += x;
    sb += y;
    sab += x * y;
    saa += x * x;
    sbb += y * y;
  }
  const double corr = (sab / n - sa / n * sb / n) /
                      std::sqrt((saa / n - sa * sa / n / n) * (sbb / n - sb * sb / n / n));
  EXPECT_LT(std::abs(corr), 4.0 / std::sqrt(n));  // 4 sigma
}

double Correlation(RandomGenerator a, RandomGenerator b, int n) {
  double sa = 0, sb = 0, sab = 0, saa = 0, sbb = 0;
  for (int i = 0; i < n; ++i) {
    const double x = Uniform01(a) - 0.5, y = Uniform01(b) - 0.5;
    sa += x;
    sb += y;
    sab += x * y;
    saa += x * x;
    sbb += y * y;
  }
  return (sab / n - sa / n * sb / n) /
         std::sqrt((saa / n - sa * sa / n / n) * (sbb / n - sb * sb / n / n));
}

TEST(RandomGeneratorTest, StreamsOfOneKeyWithDifferentNamesAreIndependent) {
  // the streams a trial uses under one key: distinct seeds, distinct sequences, no correlation
  // (also at a lag of one draw), for two experiment seeds
  const char* names[] = {"noise", "oracle", "demo", "worlds", "instantiate"};
  const int n = 20000;
  for (std::uint64_t seed : {5ULL, 20261212ULL}) {
    for (std::size_t i = 0; i < std::size(names); ++i) {
      for (std::size_t j = i + 1; j < std::size(names); ++j) {
        auto a = DeriveStream(seed, "cell/0/trial/0", names[i]);
        auto b = DeriveStream(seed, "cell/0/trial/0", names[j]);
        EXPECT_NE(DeriveSeed(seed, "cell/0/trial/0", names[i]),
                  DeriveSeed(seed, "cell/0/trial/0", names[j]));
        EXPECT_LT(std::abs(Correlation(a, b, n)), 4.0 / std::sqrt(n))
            << names[i] << " vs " << names[j];
        auto lagged = b;
        lagged();
        EXPECT_LT(std::abs(Correlation(a, lagged, n)), 4.0 / std::sqrt(n))
            << names[i] << " vs " << names[j] << " lagged";
        // no shared stretch: none of a's first 1000 outputs appears among b's first 1000
        std::set<std::uint64_t> seen;
        for (int k = 0; k < 1000; ++k) seen.insert(a());
        int shared = 0;
        for (int k = 0; k < 1000; ++k) shared += static_cast<int>(seen.count(b()));
        EXPECT_EQ(shared, 0) << names[i] << " vs " << names[j];
      }
    }
  }
}

TEST(RandomGeneratorTest, JumpMovesToADifferentSubsequence) {
  RandomGenerator a(9), b(9);
  b.Jump();
  int equal = 0;
  for (int i = 0; i < 100; ++i) equal += a() == b();
  EXPECT_EQ(equal, 0);
}

std::uint64_t TestSeed() {
  const char* env = std::getenv("RPD_TEST_SEED");
  const std::uint64_t seed = env ? std::strtoull(env, nullptr, 10) : 20261212;
  std::printf("RPD_TEST_SEED=%llu\n", static_cast<unsigned long long>(seed));
  return seed;
}

TEST(DistributionsTest, UniformIntIsUnbiasedAndInRange) {
  RandomGenerator g(TestSeed());
  std::vector<int> counts(7, 0);
  const int n = 70000;
  for (int i = 0; i < n; ++i) {
    const auto k = UniformInt(g, -3, 3);
    ASSERT_GE(k, -3);
    ASSERT_LE(k, 3);
    ++counts[static_cast<std::size_t>(k + 3)];
  }
  // chi-square with 6 degrees of freedom: 99.9 % quantile 22.46
  double chi2 = 0;
  for (int c : counts) chi2 += (c - n / 7.0) * (c - n / 7.0) / (n / 7.0);
  EXPECT_LT(chi2, 22.46);
  EXPECT_EQ(UniformInt(g, 5, 5), 5);
}

TEST(DistributionsTest, NormalMomentsMatch) {
  RandomGenerator g(TestSeed());
  const int n = 100000;
  double s = 0, ss = 0;
  for (int i = 0; i < n; ++i) {
    const double x = Normal(g, 2.0, 3.0);
    s += x;
    ss += x * x;
  }
  const double mean = s / n, var = ss / n - mean * mean;
  EXPECT_NEAR(mean, 2.0, 5 * 3.0 / std::sqrt(n));
  EXPECT_NEAR(var, 9.0, 0.15);
}

// the truncated normal's mean has a closed form: mu + sigma (phi(a) - phi(b)) / (Phi(b) - Phi(a))
double TruncatedMean(double mu, double sigma, double lo, double hi) {
  const auto pdf = [](double z) { return std::exp(-0.5 * z * z) / std::sqrt(2 * M_PI); };
  const auto cdf = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
  const double a = (lo - mu) / sigma, b = (hi - mu) / sigma;
  const double pa = std::isinf(a) ? 0.0 : pdf(a), pb = std::isinf(b) ? 0.0 : pdf(b);
  return mu + sigma * (pa - pb) / (cdf(b) - cdf(a));
}

TEST(DistributionsTest, TruncatedNormalStaysInsideAndHasTheRightMean) {
  RandomGenerator g(TestSeed());
  struct Case {
    double mu, sigma, lo, hi;
  };
  // wide around the mean, narrow around it, both tails, a far tail, a one-sided bound
  for (const Case& c : {Case{0, 1, -3, 3}, Case{0, 1, -0.5, 0.5}, Case{0, 1, 1.0, 4.0},
                        Case{0, 1, -4.0, -1.5}, Case{1, 2, 9.0, 9.5}, Case{0, 1, 2.0, INFINITY}}) {
    const int n = 40000;
    double s = 0;
    for (int i = 0; i < n; ++i) {
      const double x = TruncatedNormal(g, c.mu, c.sigma, c.lo, c.hi);
      ASSERT_GE(x, c.lo);
      ASSERT_LE(x, c.hi);
      s += x;
    }
    EXPECT_NEAR(s / n, TruncatedMean(c.mu, c.sigma, c.lo, c.hi), 0.02 * c.sigma)
        << c.lo << " " << c.hi;
  }
}

TEST(DistributionsTest, BernoulliCategoricalExponential) {
  RandomGenerator g(TestSeed());
  const int n = 60000;
  int heads = 0;
  for (int i = 0; i < n; ++i) heads += Bernoulli(g, 0.3);
  EXPECT_NEAR(heads / double(n), 0.3, 0.01);
  EXPECT_FALSE(Bernoulli(g, 0.0));
  EXPECT_TRUE(Bernoulli(g, 1.0));

  const std::vector<double> w = {1.0, 0.0, 3.0};
  std::vector<int> counts(3, 0);
  for (int i = 0; i < n; ++i) ++counts[Categorical(g, w)];
  EXPECT_EQ(counts[1], 0);
  EXPECT_NEAR(counts[2] / double(n), 0.75, 0.01);

  double s = 0;
  for (int i = 0; i < n; ++i) s += Exponential(g, 4.0);
  EXPECT_NEAR(s / n, 0.25, 0.01);
}

TEST(DistributionsTest, ShuffleIsAPermutationAndSeeded) {
  std::vector<int> a(20), b;
  std::iota(a.begin(), a.end(), 0);
  b = a;
  RandomGenerator g1(3), g2(3);
  Shuffle(g1, a);
  Shuffle(g2, b);
  EXPECT_EQ(a, b);
  std::vector<int> sorted = a;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < 20; ++i) EXPECT_EQ(sorted[static_cast<std::size_t>(i)], i);
}

TEST(DistributionsDeathTest, InvalidArgumentsAbort) {
  RandomGenerator g(1);
  EXPECT_DEATH(Uniform(g, 1.0, 0.0), "lo must not exceed hi");
  EXPECT_DEATH(Bernoulli(g, 1.5), "p must lie in");
  EXPECT_DEATH(Categorical(g, std::vector<double>{0.0, 0.0}), "weights sum to zero");
}

}  // namespace
}  // namespace rpd::core
