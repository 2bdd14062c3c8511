#pragma once
// The MPI communicator of a distributed run, with the few collectives the solvers need. Sums
// that feed the physics go through sum_in_rank_order: every rank adds the partial sums in the
// same order, so all ranks hold the same bits and a run repeats itself exactly.
#include <mpi.h>

#include <vector>

namespace uwb::par {

/// Initialises MPI once (with thread support for the cell loops) if the program has not, and
/// finalises it at exit.
void ensure_mpi();

class Comm {
 public:
  /// MPI_COMM_WORLD (initialising MPI if needed).
  static Comm world();
  /// This process alone.
  static Comm self();
  explicit Comm(MPI_Comm c);

  MPI_Comm raw() const { return comm_; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }
  void barrier() const;

  /// The sum of every rank's `partial`, added in rank order (identical bits on every rank).
  double sum_in_rank_order(double partial) const;
  /// The same for each entry of `partial`, in place (one gather for all of them).
  void sum_in_rank_order(std::vector<double>& partial) const;
  /// Each entry summed over the ranks, in place, where at most one rank's entry is not zero (a
  /// value its owner computed, the others' zero): exact, in any order.
  void sum_owned(std::vector<double>& values) const;
  /// Whether any rank's flag is set (every rank gets the same answer: a decision all take).
  bool any(bool flag) const;
  double min(double v) const;
  double max(double v) const;
  long long sum(long long v) const;
  /// Every rank's value, in rank order.
  std::vector<double> gather_all(double v) const;
  /// Sends out[q] to rank q (out has one entry per rank; this rank's own entry is kept) and
  /// returns what every rank sent here, concatenated in rank order. Collective.
  std::vector<double> all_to_all(const std::vector<std::vector<double>>& out) const;

 private:
  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
};

}  // namespace uwb::par
