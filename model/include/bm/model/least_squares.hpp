#pragma once
// Linear least squares: the coefficients b minimising |X b - y|^2, by
// Householder QR (no normal equations, so features of very different
// scales, such as 1 and W x D, keep their precision).
#include <vector>

namespace bm::model {

// rows: one vector of features per observation, all of one length n, with at
// least n rows. Throws std::invalid_argument when the rows are too few, of
// unequal length, or the features are not independent over them (naming the
// first feature, by index, that the others explain).
std::vector<double> least_squares(const std::vector<std::vector<double>>& rows,
                                  const std::vector<double>& y);

}  // namespace bm::model
