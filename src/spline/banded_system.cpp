#include "spline/banded_system.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace flypath::spline {

BandedMatrix::BandedMatrix(int n, int lower, int upper)
    : n_(n),
      lower_(lower),
      upper_(upper),
      width_(2 * lower + upper + 1),
      data_(static_cast<size_t>(n) * static_cast<size_t>(2 * lower + upper + 1), 0.0) {}

bool solveBanded(BandedMatrix& a, std::vector<glm::dvec3>& b) {
  const int n = a.size();
  const int lower = a.lower();
  const int reach = a.upper() + lower;  // U's bandwidth after row interchanges
  double largest = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - lower); j <= std::min(n - 1, i + a.upper()); ++j)
      largest = std::max(largest, std::abs(a.at(i, j)));
  const double tiny = 1e-14 * largest;
  if (!(largest > 0.0)) return false;

  for (int k = 0; k < n; ++k) {
    // Pivot: the largest entry of column k on or below the diagonal.
    const int lastRow = std::min(n - 1, k + lower);
    int pivot = k;
    for (int i = k + 1; i <= lastRow; ++i)
      if (std::abs(a.at(i, k)) > std::abs(a.at(pivot, k))) pivot = i;
    if (!(std::abs(a.at(pivot, k)) > tiny)) return false;
    const int lastColumn = std::min(n - 1, k + reach);
    if (pivot != k) {
      for (int j = k; j <= lastColumn; ++j) std::swap(a.at(k, j), a.at(pivot, j));
      std::swap(b[k], b[pivot]);
    }
    // Eliminate column k below the diagonal.
    const double diagonal = a.at(k, k);
    for (int i = k + 1; i <= lastRow; ++i) {
      const double factor = a.at(i, k) / diagonal;
      if (factor == 0.0) continue;
      a.at(i, k) = 0.0;
      for (int j = k + 1; j <= lastColumn; ++j) a.at(i, j) -= factor * a.at(k, j);
      b[i] -= factor * b[k];
    }
  }
  // Back substitution through U.
  for (int i = n - 1; i >= 0; --i) {
    glm::dvec3 sum = b[i];
    for (int j = i + 1; j <= std::min(n - 1, i + reach); ++j) sum -= a.at(i, j) * b[j];
    b[i] = sum / a.at(i, i);
  }
  return true;
}

}  // namespace flypath::spline
