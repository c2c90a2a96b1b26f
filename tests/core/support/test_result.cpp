#include "core/support/result.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <variant>

namespace phonglab {
namespace {

Result<int> parse_digit(char c) {
    if (c < '0' || c > '9') return Error{"x.txt:1:1: digit: '" + std::string(1, c) + "' is not a digit"};
    return c - '0';
}

TEST(Result, HoldsTheValueOrTheError) {
    const Result<int> seven = parse_digit('7');
    ASSERT_TRUE(seven.ok());
    EXPECT_TRUE(static_cast<bool>(seven));
    EXPECT_EQ(seven.value(), 7);
    EXPECT_EQ(*seven, 7);

    const Result<int> bad = parse_digit('x');
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().message, "x.txt:1:1: digit: 'x' is not a digit");
}

TEST(Result, AWrongAccessThrowsInsteadOfReadingTheOtherSide) {
    const Result<int> bad = parse_digit('x');
    EXPECT_THROW((void)bad.value(), std::bad_variant_access);
    const Result<int> good = parse_digit('1');
    EXPECT_THROW((void)good.error(), std::bad_variant_access);
    const Status fine;
    EXPECT_THROW((void)fine.error(), std::bad_optional_access);
}

TEST(Result, MovesMoveOnlyValuesOut) {
    Result<std::unique_ptr<int>> r = std::make_unique<int>(3);
    std::unique_ptr<int> p = std::move(r).value();
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(*p, 3);
}

TEST(Result, StatusIsSuccessOrAnError) {
    const Status ok;
    EXPECT_TRUE(ok.ok());
    const Status failed = Error{"out.png: cannot write: No space left on device"};
    ASSERT_FALSE(failed.ok());
    EXPECT_EQ(failed.error().message, "out.png: cannot write: No space left on device");
}

struct RichError {
    std::string message;
    bool exists = false;
};

TEST(Result, TakesAnErrorTypeOfItsOwn) {
    const Result<void, RichError> r = RichError{"a.json: cannot save: exists", true};
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(r.error().exists);
}

}  // namespace
}  // namespace phonglab
