#include "dem/parallel/communicator.h"

#include "core/errors.h"

#include <climits>
#include <mpi.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>

namespace chute::dem::parallel {
namespace {

int to_int(std::size_t n) {
  CHUTE_REQUIRE(n <= static_cast<std::size_t>(INT_MAX), "MPI message larger than 2 GiB");
  return static_cast<int>(n);
}

void check(int rc, const char* what) {
  CHUTE_REQUIRE(rc == MPI_SUCCESS, std::string("MPI call failed: ") + what);
}

constexpr int tag_size = 71;
constexpr int tag_data = 72;

} // namespace

MpiEnvironment::MpiEnvironment(int& argc, char**& argv) {
  int up = 0;
  MPI_Initialized(&up);
  if (up == 0) {
    // Open MPI's shared-memory transport sends messages up to its eager limit by copying through
    // shared buffers and larger ones by a kernel-assisted single copy (CMA), whose system calls
    // cost more than the copy at the tens of kB a halo forward sends each step: 36 kB took
    // 6.9 us against 4.0 us eager (exchange between 2 ranks on the 2-core build machine,
    // 2026-12-19), while 0.36-3.6 MB messages kept their single copy either way. Only a default:
    // the user's own OMPI_MCA_ settings win, and other MPIs ignore these names.
    setenv("OMPI_MCA_btl_vader_eager_limit", "65536", 0);
    setenv("OMPI_MCA_btl_vader_max_send_size", "65536", 0);
    check(MPI_Init(&argc, &argv), "MPI_Init");
    owner_ = true;
  }
}

MpiEnvironment::~MpiEnvironment() {
  if (owner_ && running())
    MPI_Finalize();
}

bool MpiEnvironment::running() {
  int up = 0, down = 0;
  MPI_Initialized(&up);
  MPI_Finalized(&down);
  return up != 0 && down == 0;
}

struct Communicator::Impl {
  MPI_Comm comm = MPI_COMM_NULL;
  int rank = 0;
  int size = 1;
  std::vector<MPI_Request> requests; // scratch of the pairwise exchanges
  std::vector<std::uint64_t> sizes_out, sizes_in;

  ~Impl() {
    if (comm != MPI_COMM_NULL && MpiEnvironment::running())
      MPI_Comm_free(&comm);
  }

  void wait_all() {
    if (!requests.empty())
      check(MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE),
            "MPI_Waitall");
    requests.clear();
  }
  void post_recv(void* data, std::size_t bytes, int from, int tag) {
    requests.emplace_back();
    check(MPI_Irecv(data, to_int(bytes), MPI_BYTE, from, tag, comm, &requests.back()), "MPI_Irecv");
  }
  void post_send(const void* data, std::size_t bytes, int to, int tag) {
    requests.emplace_back();
    // MPI_Isend takes a non-const buffer in old MPI headers only; Open MPI 4 declares it const.
    check(MPI_Isend(data, to_int(bytes), MPI_BYTE, to, tag, comm, &requests.back()), "MPI_Isend");
  }
};

Communicator::Communicator(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Communicator::~Communicator() = default;
Communicator::Communicator(Communicator&&) noexcept = default;
Communicator& Communicator::operator=(Communicator&&) noexcept = default;

Communicator Communicator::world() {
  CHUTE_REQUIRE(MpiEnvironment::running(), "Communicator::world() needs a live MpiEnvironment");
  auto impl = std::make_unique<Impl>();
  check(MPI_Comm_dup(MPI_COMM_WORLD, &impl->comm), "MPI_Comm_dup");
  MPI_Comm_rank(impl->comm, &impl->rank);
  MPI_Comm_size(impl->comm, &impl->size);
  return Communicator(std::move(impl));
}

int Communicator::rank() const {
  return impl_->rank;
}
int Communicator::size() const {
  return impl_->size;
}

void Communicator::barrier() const {
  check(MPI_Barrier(impl_->comm), "MPI_Barrier");
}

namespace {

template <class T> T reduce_one(MPI_Comm comm, T v, MPI_Datatype type, MPI_Op op) {
  T out{};
  check(MPI_Allreduce(&v, &out, 1, type, op, comm), "MPI_Allreduce");
  return out;
}

template <class T> void reduce_many(MPI_Comm comm, std::span<T> v, MPI_Datatype type, MPI_Op op) {
  if (v.empty())
    return;
  check(MPI_Allreduce(MPI_IN_PLACE, v.data(), to_int(v.size()), type, op, comm), "MPI_Allreduce");
}

} // namespace

double Communicator::sum(double v) const {
  return reduce_one(impl_->comm, v, MPI_DOUBLE, MPI_SUM);
}
double Communicator::max(double v) const {
  return reduce_one(impl_->comm, v, MPI_DOUBLE, MPI_MAX);
}
double Communicator::min(double v) const {
  return reduce_one(impl_->comm, v, MPI_DOUBLE, MPI_MIN);
}
std::uint64_t Communicator::sum(std::uint64_t v) const {
  return reduce_one(impl_->comm, v, MPI_UINT64_T, MPI_SUM);
}
std::uint64_t Communicator::max(std::uint64_t v) const {
  return reduce_one(impl_->comm, v, MPI_UINT64_T, MPI_MAX);
}
std::uint64_t Communicator::min(std::uint64_t v) const {
  return reduce_one(impl_->comm, v, MPI_UINT64_T, MPI_MIN);
}
void Communicator::sum(std::span<double> v) const {
  reduce_many(impl_->comm, v, MPI_DOUBLE, MPI_SUM);
}
void Communicator::max(std::span<double> v) const {
  reduce_many(impl_->comm, v, MPI_DOUBLE, MPI_MAX);
}
void Communicator::min(std::span<double> v) const {
  reduce_many(impl_->comm, v, MPI_DOUBLE, MPI_MIN);
}
void Communicator::sum(std::span<std::uint64_t> v) const {
  reduce_many(impl_->comm, v, MPI_UINT64_T, MPI_SUM);
}
bool Communicator::any(bool v) const {
  return max(std::uint64_t{v ? 1U : 0U}) != 0;
}

std::vector<double> Communicator::allgather(double v) const {
  std::vector<double> out(static_cast<std::size_t>(impl_->size));
  check(MPI_Allgather(&v, 1, MPI_DOUBLE, out.data(), 1, MPI_DOUBLE, impl_->comm), "MPI_Allgather");
  return out;
}

std::vector<Bytes> Communicator::allgather(std::span<const std::byte> v) const {
  const auto P = static_cast<std::size_t>(impl_->size);
  const int mine = to_int(v.size());
  std::vector<int> counts(P), displs(P);
  check(MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, impl_->comm), "MPI_Allgather");
  std::size_t total = 0;
  for (std::size_t r = 0; r < P; ++r) {
    displs[r] = to_int(total);
    total += static_cast<std::size_t>(counts[r]);
  }
  Bytes all(total);
  check(MPI_Allgatherv(v.data(), mine, MPI_BYTE, all.data(), counts.data(), displs.data(), MPI_BYTE,
                       impl_->comm),
        "MPI_Allgatherv");
  std::vector<Bytes> out(P);
  for (std::size_t r = 0; r < P; ++r) {
    const auto b = all.begin() + displs[r];
    out[r].assign(b, b + counts[r]);
  }
  return out;
}

void Communicator::broadcast(std::span<std::byte> v, int root) const {
  check(MPI_Bcast(v.data(), to_int(v.size()), MPI_BYTE, root, impl_->comm), "MPI_Bcast");
}

std::vector<Bytes> Communicator::alltoall(const std::vector<Bytes>& send) const {
  const auto P = static_cast<std::size_t>(impl_->size);
  CHUTE_REQUIRE(send.size() == P, "alltoall needs one buffer per rank");
  std::vector<int> scount(P), sdispl(P), rcount(P), rdispl(P);
  std::size_t stotal = 0;
  for (std::size_t r = 0; r < P; ++r) {
    scount[r] = to_int(send[r].size());
    sdispl[r] = to_int(stotal);
    stotal += send[r].size();
  }
  check(MPI_Alltoall(scount.data(), 1, MPI_INT, rcount.data(), 1, MPI_INT, impl_->comm),
        "MPI_Alltoall");
  std::size_t rtotal = 0;
  for (std::size_t r = 0; r < P; ++r) {
    rdispl[r] = to_int(rtotal);
    rtotal += static_cast<std::size_t>(rcount[r]);
  }
  Bytes sbuf;
  sbuf.reserve(stotal);
  for (const Bytes& b : send)
    sbuf.insert(sbuf.end(), b.begin(), b.end());
  Bytes rbuf(rtotal);
  check(MPI_Alltoallv(sbuf.data(), scount.data(), sdispl.data(), MPI_BYTE, rbuf.data(),
                      rcount.data(), rdispl.data(), MPI_BYTE, impl_->comm),
        "MPI_Alltoallv");
  std::vector<Bytes> out(P);
  for (std::size_t r = 0; r < P; ++r) {
    const auto b = rbuf.begin() + rdispl[r];
    out[r].assign(b, b + rcount[r]);
  }
  return out;
}

void Communicator::exchange(std::span<const int> peers, const std::vector<Bytes>& send,
                            std::vector<Bytes>& recv) const {
  CHUTE_REQUIRE(send.size() == peers.size(), "exchange needs one buffer per peer");
  Impl& m = *impl_;
  const std::size_t n = peers.size();
  m.sizes_out.resize(n);
  m.sizes_in.assign(n, 0);
  for (std::size_t k = 0; k < n; ++k)
    m.sizes_out[k] = send[k].size();
  for (std::size_t k = 0; k < n; ++k)
    m.post_recv(&m.sizes_in[k], sizeof(std::uint64_t), peers[k], tag_size);
  for (std::size_t k = 0; k < n; ++k)
    m.post_send(&m.sizes_out[k], sizeof(std::uint64_t), peers[k], tag_size);
  m.wait_all();
  recv.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    recv[k].resize(static_cast<std::size_t>(m.sizes_in[k]));
    m.post_recv(recv[k].data(), recv[k].size(), peers[k], tag_data);
  }
  for (std::size_t k = 0; k < n; ++k)
    m.post_send(send[k].data(), send[k].size(), peers[k], tag_data);
  m.wait_all();
}

void Communicator::exchange_sized(std::span<const int> peers,
                                  std::span<const std::span<const std::byte>> send,
                                  std::span<const std::span<std::byte>> recv) const {
  CHUTE_REQUIRE(send.size() == peers.size() && recv.size() == peers.size(),
                "exchange_sized needs one send and one receive buffer per peer");
  Impl& m = *impl_;
  for (std::size_t k = 0; k < peers.size(); ++k)
    m.post_recv(recv[k].data(), recv[k].size(), peers[k], tag_data);
  for (std::size_t k = 0; k < peers.size(); ++k)
    m.post_send(send[k].data(), send[k].size(), peers[k], tag_data);
  m.wait_all();
}

namespace {

enum class ErrorKind : std::uint64_t { input = 1, no_solution = 2, internal = 3 };

struct ErrorText {
  ErrorKind kind = ErrorKind::internal;
  std::string key;
  std::string message;
};

ErrorText describe(std::exception_ptr e, int rank) {
  const std::string where = "rank " + std::to_string(rank) + ": ";
  try {
    std::rethrow_exception(std::move(e));
  } catch (const InputError& x) {
    return {ErrorKind::input, x.key(), x.detail()};
  } catch (const NoSolution& x) {
    return {ErrorKind::no_solution, {}, x.what()};
  } catch (const std::exception& x) {
    return {ErrorKind::internal, {}, where + x.what()};
  } catch (...) {
    return {ErrorKind::internal, {}, where + "unknown exception"};
  }
}

} // namespace

void Communicator::rethrow_collective(const std::exception_ptr& local) const {
  const auto P = static_cast<std::uint64_t>(impl_->size);
  const std::uint64_t first = min(local ? static_cast<std::uint64_t>(impl_->rank) : P);
  if (first == P)
    return;
  const int root = static_cast<int>(first);
  ErrorText text;
  if (impl_->rank == root)
    text = describe(local, root);
  std::array<std::uint64_t, 3> head{static_cast<std::uint64_t>(text.kind), text.key.size(),
                                    text.message.size()};
  broadcast(std::as_writable_bytes(std::span(head)), root);
  text.kind = static_cast<ErrorKind>(head[0]);
  text.key.resize(static_cast<std::size_t>(head[1]));
  text.message.resize(static_cast<std::size_t>(head[2]));
  broadcast(std::as_writable_bytes(std::span(text.key)), root);
  broadcast(std::as_writable_bytes(std::span(text.message)), root);
  switch (text.kind) {
  case ErrorKind::input:
    throw InputError(text.key, text.message);
  case ErrorKind::no_solution:
    throw NoSolution(text.message);
  case ErrorKind::internal:
    break;
  }
  throw InternalError(text.message);
}

void Communicator::abort(const std::string& message) const {
  std::fprintf(stderr, "chute: rank %d: %s\n", impl_->rank, message.c_str());
  std::fflush(stderr);
  MPI_Abort(impl_->comm, 1);
  std::abort(); // MPI_Abort does not return; this keeps [[noreturn]] honest
}

} // namespace chute::dem::parallel
