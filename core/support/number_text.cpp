#include "core/support/number_text.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

namespace phonglab {
namespace {

std::string non_finite(double value) {
    if (std::isnan(value)) return "nan";
    return value > 0 ? "inf" : "-inf";
}

template <class T>
std::string shortest(T value) {
    if (!std::isfinite(value)) return non_finite(static_cast<double>(value));
    char buffer[64];
    const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
    if (error != std::errc{}) return non_finite(std::numeric_limits<double>::quiet_NaN());
    return std::string(buffer, end);
}

template <class T>
std::string exact(T value) {
    if (std::isfinite(value) && value == std::floor(value) && std::abs(value) < T(1e15)) {
        return std::to_string(static_cast<long long>(value));
    }
    char buffer[64];
    std::string text;
    for (int digits = 1; digits <= std::numeric_limits<T>::max_digits10; ++digits) {
        const auto printed = std::to_chars(buffer, buffer + sizeof buffer, value,
                                           std::chars_format::general, digits);
        text.assign(buffer, printed.ptr);
        T back{};
        const auto read = std::from_chars(text.data(), text.data() + text.size(), back);
        if (read.ec == std::errc{} && back == value) break;
    }
    return text;
}

}  // namespace

std::string shortest_decimal(double value) { return shortest(value); }
std::string shortest_decimal(float value) { return shortest(value); }
std::string exact_decimal(double value) { return exact(value); }
std::string exact_decimal(float value) { return exact(value); }

std::string general_decimal(double value, int significant) {
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    char buffer[512];
    const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value,
                                            std::chars_format::general, significant);
    if (error != std::errc{}) return non_finite(std::numeric_limits<double>::quiet_NaN());
    return std::string(buffer, end);
}

}  // namespace phonglab
