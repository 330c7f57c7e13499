// core/reading.h: the model as read, written by hand from the dissertation's eq. 3.1 and 3.2 and
// the PID of section 3.4.1, and the reading warnings on the mistakes users make.
#include "core/reading.h"

#include <gtest/gtest.h>

#include "tests/core/test_problems.h"

namespace dob {
namespace {

bool Says(const std::vector<std::string>& warnings, const std::string& part) {
  for (const auto& w : warnings) {
    if (w.find(part) != std::string::npos) return true;
  }
  return false;
}

TEST(AsReadTest, ThePaperAsAPersonWritesIt) {
  const ProblemAsRead r = AsRead(testing::PaperProblem());
  EXPECT_EQ(r.plant, "(s + 9)/([0.2, 8]s^2 + [3, 15]s + [12, 32])");
  EXPECT_EQ(r.nominal, "(s + 9)/(s^2 + 8s + 20)");
  EXPECT_EQ(r.controller, "(0.5s^2 + 10s + 30)/s");  // Kd = 1/2, Kp = 10, Ki = 30
  EXPECT_EQ(r.dob, "g0/(s + g0)");
  EXPECT_EQ(AsRead(testing::PaperProblem(true)).plant, "([0.2, 3]s + [6, 13])/([0.2, 8]s^2 + [3, 15]s + [12, 32])");
  EXPECT_TRUE(ReadingWarnings(testing::PaperProblem()).empty());
  EXPECT_TRUE(ReadingWarnings(testing::PaperProblem(true)).empty());
}

TEST(AsReadTest, FiltersAndExactNumbers) {
  DobProblem p = testing::PaperProblem();
  p.dob.order = 2;
  EXPECT_EQ(AsRead(p).dob, "g0^2/(s + g0)^2");
  p.dob.denominator = {Rational(7, 5)};  // t^2 + 1.4t + 1
  EXPECT_EQ(AsRead(p).dob, "g0^2/(s^2 + 1.4g0 s + g0^2)");
  p.nominal.denominator = Polynomial({Rational(1, 3), -1, 1});  // s^2 - s + 1/3: no finite decimal
  EXPECT_EQ(AsRead(p).nominal, "(s + 9)/(s^2 - s + 1/3)");
  // Decimals, small and beyond a machine integer, each exact: -3/40 = -0.075, 1/2^70, 10^30 + 1/4.
  const Rational big = Rational(Integer("1000000000000000000000000000000")) + Rational(1, 4);
  Rational tiny(1);
  mpz_mul_2exp(tiny.get_den_mpz_t(), tiny.get_den_mpz_t(), 70);
  p.nominal.numerator = Polynomial({Rational(-3, 40), tiny, big});
  EXPECT_EQ(AsRead(p).nominal,
            "(1000000000000000000000000000000.25s^2 + 0.0000000000000000000008470329472543003390683225006796419620513916015625s"
            " - 0.075)/(s^2 - s + 1/3)");
}

TEST(ReadingWarningsTest, NominalOutsideThePlantsInterval) {
  DobProblem p = testing::PaperProblem();
  p.plant.denominator.ascending[0] = testing::Range(25, 32);  // Dn's constant 20 is below it
  const std::vector<std::string> w = ReadingWarnings(p);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("the constant: 20 is outside [25, 32]"), std::string::npos) << w[0];
}

TEST(ReadingWarningsTest, APlantListWrittenTheOtherWayRound) {
  DobProblem p = testing::PaperProblem();
  std::reverse(p.plant.denominator.ascending.begin(), p.plant.denominator.ascending.end());
  EXPECT_TRUE(Says(ReadingWarnings(p), "denominator fits the nominal model only when its list is reversed"));
}

TEST(ReadingWarningsTest, DegreesThatDisagree) {
  DobProblem p = testing::PaperProblem();
  p.plant.denominator.ascending.push_back(testing::Range(1, 2));  // degree 3 against Dn's 2
  EXPECT_TRUE(Says(ReadingWarnings(p), "the plant's denominator has degree 3 and the nominal model's degree 2"));
}

// Every list of the paper written in ascending powers: Gn = (9s + 1)/(20s^2 + 8s + 1). The
// nominal model still lies in the (reversed) plant's box, so only the "ends in 1" mark shows it.
TEST(ReadingWarningsTest, EveryListAscending) {
  DobProblem p = testing::PaperProblem();
  for (auto* u : {&p.plant.numerator, &p.plant.denominator}) std::reverse(u->ascending.begin(), u->ascending.end());
  p.nominal = {Polynomial({1, 9}), Polynomial({1, 8, 20})};
  const std::vector<std::string> w = ReadingWarnings(p);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("reverse every list"), std::string::npos) << w[0];
}

}  // namespace
}  // namespace dob
