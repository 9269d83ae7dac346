// SOMBRA_CHECK: a broken invariant throws naming the expression and both operands.
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "sombra/util/check.hpp"

namespace sombra {
namespace {

std::string failure(void (*f)()) {
  try {
    f();
  } catch (const std::logic_error& e) {
    return e.what();
  }
  return "";
}

TEST(Check, AFailedComparisonPrintsTheExpressionAndBothOperands) {
  const std::string what = failure([] {
    const size_t lights = 3;
    const unsigned layers = 2;
    SOMBRA_CHECK_LE(lights, layers);
  });
  EXPECT_NE(what.find("lights <= layers"), std::string::npos) << what;
  EXPECT_NE(what.find("3 vs 2"), std::string::npos) << what;
  EXPECT_NE(what.find("check_test.cpp"), std::string::npos) << what;
}

TEST(Check, APlainConditionNamesItself) {
  const std::string what = failure([] {
    const int* pointer = nullptr;
    SOMBRA_CHECK(pointer != nullptr);
  });
  EXPECT_NE(what.find("pointer != nullptr"), std::string::npos) << what;
}

TEST(Check, KeptInvariantsDoNotThrowAndEvaluateOnce) {
  int calls = 0;
  const auto next = [&] { return ++calls; };
  EXPECT_NO_THROW(SOMBRA_CHECK_EQ(next(), 1));
  EXPECT_NO_THROW(SOMBRA_CHECK_LT(1, 2));
  EXPECT_NO_THROW(SOMBRA_CHECK_GE(2.5, 2.5));
  EXPECT_NO_THROW(SOMBRA_CHECK_NE(std::string("a"), std::string("b")));
  EXPECT_EQ(calls, 1);
  EXPECT_THROW(SOMBRA_CHECK_GT(1, 2), std::logic_error);
}

}  // namespace
}  // namespace sombra
