// Must show 3: the ITF1788 vectors in shared/itf1788 against aa::Interval in containment mode.
#include <gtest/gtest.h>

#include "itl.hpp"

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
}

}  // namespace
