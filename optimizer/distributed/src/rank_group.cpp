#include "tbmdem/distributed/rank_group.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#ifdef TBMDEM_WITH_MPI
#include <mpi.h>
#endif

namespace tbmdem::distributed {
namespace {

bool g_group_exists = false;

/// The launchers' environment: OpenMPI's mpirun, PMIx (srun, prterun), MPICH's hydra.
bool started_by_a_launcher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

int local_size_from_environment() {
  for (const char* v : {"OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS", "SLURM_NTASKS_PER_NODE"})
    if (const char* s = std::getenv(v)) {
      const int n = std::atoi(s);
      if (n > 0) return n;
    }
  return 0;
}

}  // namespace

bool built_with_mpi() {
#ifdef TBMDEM_WITH_MPI
  return true;
#else
  return false;
#endif
}

RankGroup::RankGroup() {
  if (g_group_exists) throw std::logic_error("only one RankGroup may exist at a time");
  g_group_exists = true;
#ifdef TBMDEM_WITH_MPI
  if (!started_by_a_launcher()) return;
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) {
    int provided = 0;
    // Funneled: only the thread that made the group calls MPI; TBB's workers never do.
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  }
  mpi_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  const int local = local_size_from_environment();
  local_size_ = local > 0 ? local : size_;
#else
  if (started_by_a_launcher() && std::getenv("OMPI_COMM_WORLD_RANK") &&
      std::atoi(std::getenv("OMPI_COMM_WORLD_RANK")) == 0)
    std::fprintf(stderr, "tbm: this program was built without MPI: every rank runs the whole job on its own\n");
#endif
}

RankGroup::~RankGroup() {
#ifdef TBMDEM_WITH_MPI
  if (mpi_) {
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (!finalised) MPI_Finalize();
  }
#endif
  g_group_exists = false;
}

std::string RankGroup::broadcast(const std::string& text) const {
#ifdef TBMDEM_WITH_MPI
  if (mpi_ && size_ > 1) {
    unsigned long long length = text.size();
    MPI_Bcast(&length, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
    std::string out = rank_ == 0 ? text : std::string(length, '\0');
    if (length > 0) MPI_Bcast(out.data(), int(length), MPI_CHAR, 0, MPI_COMM_WORLD);
    return out;
  }
#endif
  return text;
}

void RankGroup::barrier() const {
#ifdef TBMDEM_WITH_MPI
  if (mpi_ && size_ > 1) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

void RankGroup::abort(int exit_code) const {
  std::fflush(stderr);
  std::fflush(stdout);
#ifdef TBMDEM_WITH_MPI
  if (mpi_ && size_ > 1) MPI_Abort(MPI_COMM_WORLD, exit_code);
#endif
  std::exit(exit_code);
}

void RankGroup::silence_followers() {
  if (is_root() || error_fd_ != 2) return;
  std::fflush(stdout);
  std::fflush(stderr);
  error_fd_ = ::dup(2);
  const int null_fd = ::open("/dev/null", O_WRONLY);
  if (null_fd >= 0) {
    ::dup2(null_fd, 1);
    ::dup2(null_fd, 2);
    ::close(null_fd);
  }
}

void RankGroup::report_error(const std::string& line) const {
  const std::string text = line + "\n";
  if (::write(error_fd_, text.data(), text.size()) < 0) {
    // nothing left to tell it to
  }
}

std::string RankGroup::label() const {
  return size_ > 1 ? "rank " + std::to_string(rank_) + " of " + std::to_string(size_) : std::string();
}

}  // namespace tbmdem::distributed
