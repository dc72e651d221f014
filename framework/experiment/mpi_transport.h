#pragma once

// The little MPI an experiment needs: rank 0 owns the database, the others send finished trials to
// it. Without MPI (or when rpd was not started by mpirun) this is a one-rank context. MPI is
// initialized on first use only when the environment says mpirun started the process
// (OMPI_COMM_WORLD_SIZE / PMI_SIZE), and finalized at exit.

#include <cstdint>
#include <string>

namespace rpd::experiment {

class MpiContext {
 public:
  int rank = 0;
  int size = 1;

  /// The process's context (initializes MPI when started by mpirun).
  static const MpiContext& Get();

  /// Rank 0's `text` on every rank.
  std::string Broadcast(const std::string& text) const;

  /// A worker rank sends one finished trial to rank 0.
  void SendResult(int cell, int trial, std::uint64_t seed, const std::string& json) const;

  struct Received {
    int cell = 0;
    int trial = 0;
    std::uint64_t seed = 0;
    std::string json;
  };
  /// Rank 0 receives the next finished trial from any rank.
  Received ReceiveResult() const;

  void Barrier() const;

  /// Whether rpd was built with MPI support.
  static bool Available();
};

}  // namespace rpd::experiment
