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

}  // namespace bm::cli
