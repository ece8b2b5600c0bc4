// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SOLVERS_ROW_ASSEMBLY_H
#define CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SOLVERS_ROW_ASSEMBLY_H

// Assembly of a square sparse matrix straight into compressed rows, for systems whose entries
// come edge by edge in any row order (the stiffness matrices of a mesh). Why not Eigen's
// setFromTriplets: on a million-face mesh the triplets alone take 16 bytes per entry (over
// 100 MB), and setFromTriplets goes through a transposed copy; here the entries go to their
// rows at once (a counting pass first sizes the rows), and the matrix is the same, bit for bit:
// the diagonal is summed in the order of the calls, as setFromTriplets sums duplicates, and
// every entry given is kept (explicit zeros too).

#include <CGAL/Surface_mesh_analysis/internal/solvers/solver_types.h>

#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_analysis {
namespace internal {
namespace solvers {

class Row_assembly
{
public:
  explicit Row_assembly(long rows)
      : rows_(rows), start_(std::size_t(rows) + 2, 0), diagonal_(std::size_t(rows), 0.)
  {}

  // Pass 1: announces one off-diagonal entry of `row`.
  void count(long row) { ++start_[std::size_t(row) + 2]; }

  // Between the passes: sizes the rows.
  void allocate()
  {
    // start_[r + 2] held the count of row r; after this, start_[r + 1] is where row r begins and
    // serves as its cursor in pass 2, which leaves it where row r ends, that is where row r + 1
    // begins: start_[0..rows] are then the row offsets.
    for (std::size_t r = 2; r < start_.size(); ++r)
      start_[r] += start_[r - 1];
    inner_.resize(std::size_t(start_.back()));
    values_.resize(inner_.size());
  }

  // Pass 2: the entries, in any order; as many as were counted in each row.
  void add(long row, int col, double value)
  {
    const std::size_t p = std::size_t(start_[std::size_t(row) + 1]++);
    inner_[p] = col;
    values_[p] = value;
  }
  void add_to_diagonal(long row, double value) { diagonal_[std::size_t(row)] += value; }

  // The matrix: every row sorted by column (stably, duplicates summed in the order they came),
  // its diagonal included.
  void finish(Row_matrix& out) const
  {
    Row_matrix M(rows_, rows_);
    M.reserve(long(inner_.size()) + rows_);
    std::vector<std::pair<int, double>> row;
    for (long r = 0; r < rows_; ++r) {
      row.clear();
      row.emplace_back(int(r), diagonal_[std::size_t(r)]);
      for (long p = start_[std::size_t(r)]; p < start_[std::size_t(r) + 1]; ++p)
        row.emplace_back(inner_[std::size_t(p)], values_[std::size_t(p)]);
      insertion_sort(row);
      M.startVec(r);
      for (std::size_t k = 0; k < row.size();) {
        const int col = row[k].first;
        double sum = row[k].second;
        for (++k; k < row.size() && row[k].first == col; ++k)
          sum += row[k].second;
        M.insertBack(r, col) = sum;
      }
    }
    M.finalize();
    out.swap(M);
  }

private:
  // Stable, and the fastest for the few entries of a mesh row.
  static void insertion_sort(std::vector<std::pair<int, double>>& row)
  {
    for (std::size_t i = 1; i < row.size(); ++i) {
      const auto entry = row[i];
      std::size_t j = i;
      for (; j > 0 && row[j - 1].first > entry.first; --j)
        row[j] = row[j - 1];
      row[j] = entry;
    }
  }

  long rows_;
  std::vector<long> start_;
  std::vector<double> diagonal_;
  std::vector<int> inner_;
  std::vector<double> values_;
};

} // namespace solvers
} // namespace internal
} // namespace Surface_mesh_analysis
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_ANALYSIS_INTERNAL_SOLVERS_ROW_ASSEMBLY_H
