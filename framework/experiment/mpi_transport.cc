#include "framework/experiment/mpi_transport.h"

#include <cstdlib>
#include <cstring>
#include <vector>

#include "framework/core/error.h"

#ifdef RPD_HAVE_MPI
#include <mpi.h>
#endif

namespace rpd::experiment {

namespace {
bool StartedByMpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr;
}
constexpr int kResultTag = 17;
}  // namespace

bool MpiContext::Available() {
#ifdef RPD_HAVE_MPI
  return true;
#else
  return false;
#endif
}

const MpiContext& MpiContext::Get() {
  static const MpiContext context = [] {
    MpiContext c;
#ifdef RPD_HAVE_MPI
    if (StartedByMpirun()) {
      int provided = 0;
      MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
      MPI_Comm_rank(MPI_COMM_WORLD, &c.rank);
      MPI_Comm_size(MPI_COMM_WORLD, &c.size);
      std::atexit([] {
        int finalized = 0;
        MPI_Finalized(&finalized);
        if (!finalized) MPI_Finalize();
      });
    }
#endif
    return c;
  }();
  return context;
}

std::string MpiContext::Broadcast(const std::string& text) const {
  if (size == 1) return text;
#ifdef RPD_HAVE_MPI
  long long n = static_cast<long long>(text.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  std::string out = rank == 0 ? text : std::string(static_cast<std::size_t>(n), '\0');
  MPI_Bcast(out.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
  return out;
#else
  return text;
#endif
}

void MpiContext::SendResult(int cell, int trial, std::uint64_t seed,
                            const std::string& json) const {
#ifdef RPD_HAVE_MPI
  // header (cell, trial, seed) then the JSON, in one message
  std::vector<char> buffer(sizeof(int) * 2 + sizeof(std::uint64_t) + json.size());
  std::memcpy(buffer.data(), &cell, sizeof(int));
  std::memcpy(buffer.data() + sizeof(int), &trial, sizeof(int));
  std::memcpy(buffer.data() + 2 * sizeof(int), &seed, sizeof(std::uint64_t));
  std::memcpy(buffer.data() + 2 * sizeof(int) + sizeof(std::uint64_t), json.data(), json.size());
  MPI_Send(buffer.data(), static_cast<int>(buffer.size()), MPI_CHAR, 0, kResultTag, MPI_COMM_WORLD);
#else
  (void)cell;
  (void)trial;
  (void)seed;
  (void)json;
  RPD_DEMAND(false, "SendResult without MPI");
#endif
}

MpiContext::Received MpiContext::ReceiveResult() const {
  Received r;
#ifdef RPD_HAVE_MPI
  MPI_Status status;
  MPI_Probe(MPI_ANY_SOURCE, kResultTag, MPI_COMM_WORLD, &status);
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::vector<char> buffer(static_cast<std::size_t>(count));
  MPI_Recv(buffer.data(), count, MPI_CHAR, status.MPI_SOURCE, kResultTag, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  const std::size_t header = sizeof(int) * 2 + sizeof(std::uint64_t);
  RPD_DEMAND(buffer.size() >= header, "short MPI result message");
  std::memcpy(&r.cell, buffer.data(), sizeof(int));
  std::memcpy(&r.trial, buffer.data() + sizeof(int), sizeof(int));
  std::memcpy(&r.seed, buffer.data() + 2 * sizeof(int), sizeof(std::uint64_t));
  r.json.assign(buffer.data() + header, buffer.size() - header);
#else
  RPD_DEMAND(false, "ReceiveResult without MPI");
#endif
  return r;
}

void MpiContext::Barrier() const {
#ifdef RPD_HAVE_MPI
  if (size > 1) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

}  // namespace rpd::experiment
