#pragma once
// Numbers as the reports print them. Both ignore the C locale's decimal
// separator (std::to_chars), so reports and SVG files read the same anywhere.
#include <string>

namespace bm::cli {

// v with `decimals` digits after the point: fixed(0.99912, 3) = "0.999".
std::string fixed(double v, int decimals);

// Large rates with a unit prefix and a trailing space before the unit:
// si(3.8e8, 1) = "380.0 M", si(95100, 1) = "95.1 k", si(12, 1) = "12.0 ".
std::string si(double v, int decimals);

// A figure to compare by eye: an integral value as an integer ("1036270",
// never "1.03627e+06"), any other with `digits` significant digits in fixed
// notation: significant(0.0513575, 4) = "0.05136"; "inf", "-inf", "nan".
std::string significant(double v, int digits);

}  // namespace bm::cli
