// The ITF1788 vectors in shared/itf1788 against aa::Interval in containment mode.
#include <gtest/gtest.h>
#include <mpfr.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "aa/rounding.hpp"
#include "itl.hpp"
#include "test_folder.hpp"

namespace {

TEST(Itf1788, BothFilesContainEveryExpectedResult) {
  const std::string dir = std::string(SHADEBAKE_SHARED_DIR) + "/itf1788/";
  aa_itl::Summary total;
  for (const char* name : {"libieeep1788_elem.itl", "fi_lib.itl"}) {
    const aa_itl::Summary s = aa_itl::run_file(dir + name);
    aa_itl::print(name, s);
    EXPECT_GT(s.cases_run, 100) << name;
    total.merge(s);
  }
  aa_itl::print("both files", total);
  EXPECT_EQ(total.failures, 0);
  EXPECT_TRUE(total.parse_errors.empty());
  EXPECT_EQ(total.domain_flagged, total.domain_cases);
  // The functions added for the shaders run on their vectors.
  for (const char* op : {"asin", "acos", "sinh", "cosh", "tanh", "exp2", "log2", "log10"})
    EXPECT_GT(total.run_per_op[op], 30) << op;
}

// Compares a double with a decimal string exactly (MPFR at 400 bits holds these decimals closely
// enough to order them against any double: none of them is a double).
int compare_decimal(double d, const char* decimal) {
  mpfr_t x, y;
  mpfr_init2(x, 400);
  mpfr_init2(y, 400);
  mpfr_set_d(x, d, MPFR_RNDN);
  mpfr_set_str(y, decimal, 10, MPFR_RNDN);
  const int c = mpfr_cmp(x, y);
  mpfr_clear(x);
  mpfr_clear(y);
  return c;
}

// Expected bounds that are not doubles are rounded outward: the lower one down, the upper one up,
// and each to the adjacent double (not further).
TEST(Itf1788, ExpectedBoundsRoundOutward) {
  for (const char* v : {"8.0e-17", "0.1", "1.0e-300", "3.3", "123456789.123456789"}) {
    for (const char* sign : {"", "-"}) {
      const std::string d = std::string(sign) + v;
      const auto r = aa_itl::parse_interval("[" + d + ", " + d + "]");
      ASSERT_TRUE(r.has_value()) << d;
      EXPECT_LT(compare_decimal(r->first, d.c_str()), 0) << d;
      EXPECT_GT(compare_decimal(r->second, d.c_str()), 0) << d;
      EXPECT_EQ(r->second, aa::next_up(r->first)) << d;
    }
  }
  const auto exact = aa_itl::parse_interval("[-0x1.8p-3, 0.25]");
  ASSERT_TRUE(exact.has_value());
  EXPECT_EQ(exact->first, -0.1875);
  EXPECT_EQ(exact->second, 0.25);
  const auto inf = aa_itl::parse_interval("[-infinity, 1]");
  ASSERT_TRUE(inf.has_value());
  EXPECT_EQ(inf->first, -aa::kInf);
  EXPECT_FALSE(aa_itl::parse_interval("[empty]").has_value());
}

// A file with boolean operations (set relations) is read: those cases are skipped and counted,
// not failures or parse errors, and the interval cases beside them run.
TEST(Itf1788, BooleanCasesAreSkippedAndCounted) {
  const auto path = test_support::test_folder() / "boolean_test.itl";
  {
    std::ofstream f(path);
    f << "testcase minimal_equal_test {\n    equal [1.0,2.0] [1.0,2.0] = true;\n"
         "    subset [1.0,2.0] [0.0,3.0] = true;\n    interior [0.0,4.0] [0.0,4.0] = false;\n"
         "    isEmpty [empty] = true;\n    overlap [1.0,2.0] [3.0,4.0] = before;\n}\n"
         "testcase minimal_add_test {\n    add [1.0,2.0] [1.0,2.0] = [2.0,4.0];\n"
         "    div [1.0,2.0] [3.0,3.0] = [0X1.5555555555555P-2,0X1.5555555555556P-1] signal Inexact;\n}\n";
  }
  const aa_itl::Summary s = aa_itl::run_file(path.string());
  EXPECT_EQ(s.skipped_boolean, 5);
  EXPECT_EQ(s.cases_run, 2);
  EXPECT_EQ(s.passed, 2);
  EXPECT_GE(s.tightest, 1);
  EXPECT_EQ(s.failures, 0);
  EXPECT_TRUE(s.parse_errors.empty());
}

}  // namespace
