// Numbers as text, locale-independent (std::to_chars only: LC_NUMERIC never changes a decimal
// point) and the same bytes for the same value on every run.
#pragma once

#include <string>

namespace phonglab {

// The shortest text that reads back as the same value, as std::to_chars without a precision
// writes it: "0.1", "76.8", "1e+06", "1e-04", "-0"; a float in its own precision (0.1f is
// "0.1"). Infinities are "inf" / "-inf", a NaN is "nan".
std::string shortest_decimal(double value);
std::string shortest_decimal(float value);

// Whole numbers in full ("1000000", below 1e15), the rest with the fewest significant digits
// that read back as the same value, in printf's %g layout ("0.0001", "1e-05",
// "1.0000000000000002e+30"): for messages that must show exactly why a value fails.
std::string exact_decimal(double value);
std::string exact_decimal(float value);

// `significant` significant digits in printf's %.<significant>g layout, trailing zeros dropped
// ("0.333333", "1e+06"); infinities "inf" / "-inf", a NaN "nan" or "-nan".
std::string general_decimal(double value, int significant);

}  // namespace phonglab
