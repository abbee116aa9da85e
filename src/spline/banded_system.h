#pragma once

// Banded linear systems A x = b with vector right-hand sides: the collocation matrices of
// B-spline interpolation have at most m non-zeros per row, next to the diagonal.

#include <vector>

#include <glm/vec3.hpp>

namespace flypath::spline {

// An n x n matrix whose entry (i, j) may be non-zero only for i - lower <= j <= i + upper.
// Row i stores columns i - lower ... i + upper + lower: the extra `lower` columns hold the
// fill-in that row interchanges create during elimination (as LAPACK's dgbtrf stores it).
class BandedMatrix {
 public:
  BandedMatrix(int n, int lower, int upper);

  int size() const { return n_; }
  int lower() const { return lower_; }
  int upper() const { return upper_; }
  // Entry (i, j); j must lie in row i's stored columns.
  double& at(int i, int j) { return data_[index(i, j)]; }
  double at(int i, int j) const { return data_[index(i, j)]; }
  bool stored(int i, int j) const { return j >= i - lower_ && j <= i + upper_ + lower_; }

 private:
  size_t index(int i, int j) const {
    return static_cast<size_t>(i) * width_ + static_cast<size_t>(j - i + lower_);
  }
  int n_;
  int lower_;
  int upper_;
  int width_;
  std::vector<double> data_;
};

// Solves A x = b in place (b becomes x) by Gaussian elimination with partial pivoting
// restricted to the band (LAPACK dgbsv's algorithm): O(n (lower + upper) lower) work, stable
// for the totally positive collocation matrices of B-spline interpolation (de Boor, "A
// Practical Guide to Splines", ch. XIII) and for the others it is used on here. `a` is
// overwritten by its factors. Returns false, leaving b unspecified, when a pivot is zero or
// below 1e-14 of the largest entry: the system is singular to working precision.
bool solveBanded(BandedMatrix& a, std::vector<glm::dvec3>& b);

}  // namespace flypath::spline
