#include "bm/model/least_squares.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace bm::model {

std::vector<double> least_squares(const std::vector<std::vector<double>>& rows,
                                  const std::vector<double>& y) {
  const std::size_t m = rows.size();
  const std::size_t n = m == 0 ? 0 : rows[0].size();
  if (n == 0) throw std::invalid_argument("least squares: no features");
  if (y.size() != m) throw std::invalid_argument("least squares: rows and values differ in number");
  if (m < n) {
    throw std::invalid_argument("least squares: " + std::to_string(m) + " observations for " +
                                std::to_string(n) + " features");
  }
  // Columns scaled to unit length, so that the rank test is scale-free.
  std::vector<std::vector<double>> a(n, std::vector<double>(m));  // a[column][row]
  std::vector<double> scale(n, 0.0);
  for (std::size_t i = 0; i < m; ++i) {
    if (rows[i].size() != n) throw std::invalid_argument("least squares: rows of unequal length");
    for (std::size_t j = 0; j < n; ++j) a[j][i] = rows[i][j];
  }
  for (std::size_t j = 0; j < n; ++j) {
    double s = 0.0;
    for (double v : a[j]) s += v * v;
    scale[j] = std::sqrt(s);
    if (scale[j] == 0.0) {
      throw std::invalid_argument("least squares: feature " + std::to_string(j) + " is always 0");
    }
    for (double& v : a[j]) v /= scale[j];
  }
  std::vector<double> b = y;
  for (std::size_t k = 0; k < n; ++k) {
    double norm = 0.0;
    for (std::size_t i = k; i < m; ++i) norm += a[k][i] * a[k][i];
    norm = std::sqrt(norm);
    if (norm < 1e-9) {
      throw std::invalid_argument("least squares: feature " + std::to_string(k) +
                                  " is not independent of the ones before it");
    }
    const double alpha = a[k][k] > 0 ? -norm : norm;
    std::vector<double> v(m, 0.0);
    for (std::size_t i = k; i < m; ++i) v[i] = a[k][i];
    v[k] -= alpha;
    double vv = 0.0;
    for (std::size_t i = k; i < m; ++i) vv += v[i] * v[i];
    const auto reflect = [&](std::vector<double>& col) {
      double d = 0.0;
      for (std::size_t i = k; i < m; ++i) d += v[i] * col[i];
      const double f = 2.0 * d / vv;
      for (std::size_t i = k; i < m; ++i) col[i] -= f * v[i];
    };
    for (std::size_t j = k; j < n; ++j) reflect(a[j]);
    reflect(b);
  }
  std::vector<double> x(n, 0.0);
  for (std::size_t k = n; k-- > 0;) {
    double s = b[k];
    for (std::size_t j = k + 1; j < n; ++j) s -= a[j][k] * x[j];
    x[k] = s / a[k][k];
  }
  for (std::size_t j = 0; j < n; ++j) x[j] /= scale[j];
  return x;
}

}  // namespace bm::model
