#include "core/ensemble/distributed.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <exception>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "core/ensemble/thread_pool.hpp"
#include "core/ensemble/tiles.hpp"
#include "core/io/number.hpp"

#ifdef MAGPEND_HAVE_MPI
#include <mpi.h>
#endif

namespace magpend {
namespace {

std::string ThisHost() {
  char buf[256] = {0};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

// A tile's failure, carried between ranks: the exception's kind and message.
struct TileError {
  std::size_t tile = 0;
  int kind = 0;  // 1 invalid_argument, 2 any other exception, 3 not computed (after a failure)
  std::string message;
};

TileError Capture(std::size_t t) {
  try {
    throw;
  } catch (const std::invalid_argument& e) {
    return {t, 1, e.what()};
  } catch (const std::exception& e) {
    return {t, 2, e.what()};
  } catch (...) {
    return {t, 2, "unknown exception"};
  }
}

[[noreturn]] void Rethrow(const TileError& e) {
  if (e.kind == 1) throw std::invalid_argument(e.message);
  throw std::runtime_error(e.message);
}

// Serial path: both callbacks on the threads of this process.
void RunLocal(std::size_t count, int threads, const TileCompute& compute, const TileStore& store) {
  RunTiles(count, threads, [&](std::size_t t) {
    TileBuffer b;
    compute(t, &b);
    store(t, &b);
  });
}

bool distributing = false;
std::vector<long> tile_counts;  // rank 0: tiles computed per rank since TakeTileCounts

}  // namespace

#ifndef MAGPEND_HAVE_MPI

namespace cluster {
void Init(int*, char***) {}
void Finalize() {}
int Rank() { return 0; }
int Size() { return 1; }
const std::vector<std::string>& Hosts() {
  static const std::vector<std::string> hosts{ThisHost()};
  return hosts;
}
std::string Library() { return ""; }
std::vector<long> TakeTileCounts() { return {}; }
void SetDistributing(bool on) { distributing = on; }
bool Distributing() { return distributing; }
void Barrier() {}
int FromRankZero(int value) { return value; }
std::string TextFromRankZero(const std::string& text) { return text; }
int MinOverRanks(int value) { return value; }
void Abort(const std::string& message, int code) {
  std::cerr << message << std::endl;
  std::_Exit(code);
}
}  // namespace cluster

int TileThreads(int threads) { return threads > 0 ? threads : DefaultThreads(); }

void RunDistributedTiles(std::size_t count, int threads, const TileCompute& compute,
                         const TileStore& store) {
  RunLocal(count, threads, compute, store);
}

#else  // MAGPEND_HAVE_MPI

namespace {

bool started = false;  // MPI_Init_thread was called by Init
int rank = 0, size = 1;
std::vector<std::string> hosts;
std::uint64_t section = 0;  // RunDistributedTiles calls so far, the same on every rank

enum Tag : int { kRequest = 101, kTile = 102, kNone = 103, kResult = 104 };

// The launchers' environment: Open MPI's mpirun, PMI (MPICH, Slurm's PMI2) or PMIx (srun).
bool LaunchedAsRank() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

double TimeoutSeconds() {
  if (const char* v = std::getenv("MAGPEND_MPI_TIMEOUT_S")) {
    const std::optional<double> s = ParseNumber(v);
    if (s && *s > 0) return *s;
  }
  return 600.0;
}

// MAGPEND_MPI_FAULT=exit:R, stall:R or throw:R makes worker rank R leave the job, go silent, or
// fail in its first tile (for the tests of what the job does then). "" when none is meant here.
std::string Fault() {
  const char* v = std::getenv("MAGPEND_MPI_FAULT");
  if (v == nullptr || rank == 0) return "";
  const std::string s(v);
  const auto colon = s.find(':');
  if (colon == std::string::npos || std::atoi(s.c_str() + colon + 1) != rank) return "";
  return s.substr(0, colon);
}

void MaybeFault() {
  const std::string f = Fault();
  if (f == "exit") std::_Exit(3);
  if (f == "stall")
    for (;;) std::this_thread::sleep_for(std::chrono::seconds(60));
}

void Pause() { std::this_thread::sleep_for(std::chrono::microseconds(200)); }

// Waits for a non-blocking request without spinning (a blocking MPI call would busy-poll a core
// that the computing threads need).
void WaitPolling(MPI_Request* r) {
  int done = 0;
  for (;;) {
    MPI_Test(r, &done, MPI_STATUS_IGNORE);
    if (done) return;
    Pause();
  }
}

void SendBytes(int to, int tag, const std::string& bytes) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD);
}

std::string ReceiveBytes(const MPI_Status& st) {
  int n = 0;
  MPI_Get_count(&st, MPI_BYTE, &n);
  std::string bytes(static_cast<std::size_t>(n), '\0');
  MPI_Recv(bytes.data(), n, MPI_BYTE, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return bytes;
}

// Every rank gets rank 0's `bytes` (in chunks below 2 GiB, MPI's int counts).
void Broadcast(std::string* bytes) {
  std::uint64_t n = bytes->size();
  MPI_Request r;
  MPI_Ibcast(&n, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD, &r);
  WaitPolling(&r);
  bytes->resize(n);
  constexpr std::uint64_t kChunk = 1u << 30;
  for (std::uint64_t at = 0; at < n; at += kChunk) {
    MPI_Ibcast(bytes->data() + at, static_cast<int>(std::min(kChunk, n - at)), MPI_BYTE, 0,
               MPI_COMM_WORLD, &r);
    WaitPolling(&r);
  }
}

int RanksOnThisHost() {
  return static_cast<int>(
      std::count(hosts.begin(), hosts.end(), hosts[static_cast<std::size_t>(rank)]));
}

// A count the user gave (the spec, --threads, MAGPEND_THREADS) is each rank's; without one, the
// host's cores are shared among its ranks.
int ThreadsPerRank(int threads) {
  if (threads > 0) return threads;
  if (const int d = DefaultThreads(); d != HardwareThreads()) return d;
  return std::max(1, HardwareThreads() / std::max(1, RanksOnThisHost()));
}

void Count(int r) {
  if (tile_counts.size() < static_cast<std::size_t>(size))
    tile_counts.resize(static_cast<std::size_t>(size), 0);
  ++tile_counts[static_cast<std::size_t>(r)];
}

// What one rank's compute threads share with its main thread (the only one that calls MPI).
struct LocalWork {
  std::mutex mutex;
  std::deque<std::size_t> queue;  // tiles to compute (workers: handed out by rank 0)
  bool closed = false;            // no more tiles will come
  std::vector<std::pair<std::size_t, TileBuffer> > finished;
  std::vector<TileError> errors;
  int busy = 0;
};

// Compute threads: take a tile, compute it, hand the bytes back.
void ComputeLoop(LocalWork* w, const TileCompute& compute, std::atomic<bool>* stop) {
  for (;;) {
    std::size_t t;
    {
      std::unique_lock lock(w->mutex);
      while (w->queue.empty() && !w->closed) {
        lock.unlock();
        Pause();
        lock.lock();
      }
      if (w->queue.empty()) return;
      t = w->queue.front();
      w->queue.pop_front();
      ++w->busy;
    }
    TileBuffer b;
    std::optional<TileError> err;
    if (stop->load()) {
      err = TileError{t, 3, ""};  // no tile starts after one failed
    } else {
      try {
        static std::atomic<bool> thrown{false};
        if (Fault() == "throw" && !thrown.exchange(true))
          throw std::runtime_error("MAGPEND_MPI_FAULT: tile " + std::to_string(t) +
                                   " failed on rank " + std::to_string(rank));
        compute(t, &b);
      } catch (...) {
        err = Capture(t);
        stop->store(true);
      }
    }
    std::lock_guard lock(w->mutex);
    --w->busy;
    if (err) w->errors.push_back(*err);
    w->finished.emplace_back(t, std::move(b));
  }
}

// A result message: section, tile, error kind (0: none), then the error's text or the bytes.
std::string PackResult(std::size_t t, const TileBuffer& b, const TileError* e) {
  TileBuffer m;
  m.Put<std::uint64_t>(section);
  m.Put<std::uint64_t>(t);
  m.Put<int>(e != nullptr ? e->kind : 0);
  m.bytes().append(e != nullptr ? e->message : b.bytes());
  return m.bytes();
}

void Master(std::size_t count, int threads, const TileCompute& compute, const TileStore& store,
            std::vector<std::string>* results, std::vector<TileError>* errors) {
  std::atomic<bool> stop{false};
  std::size_t next = 0;
  LocalWork local;
  const int n_threads = ThreadsPerRank(threads);
  // Rank 0 keeps its threads busy with tiles it takes from the same counter.
  const auto take = [&]() -> std::optional<std::size_t> {
    if (stop.load() || next >= count) return std::nullopt;
    return next++;
  };
  {
    std::lock_guard lock(local.mutex);
    for (int i = 0; i <= n_threads; ++i)  // one queued beyond the threads: none waits for the next
      if (auto t = take()) local.queue.push_back(*t);
  }
  std::vector<std::thread> pool;
  for (int i = 0; i < n_threads; ++i)
    pool.emplace_back(ComputeLoop, &local, std::cref(compute), &stop);

  struct Worker {
    std::map<std::size_t, std::chrono::steady_clock::time_point> held;  // tile -> when handed out
    bool joined = false;  // asked for tiles in this section
    bool told_none = false;
  };
  const auto section_start = std::chrono::steady_clock::now();
  std::vector<Worker> workers(static_cast<std::size_t>(size));
  const double timeout = TimeoutSeconds();
  std::size_t received = 0;  // results from workers and from this rank's threads
  const auto hand_out = [&](int to, int n) {
    Worker& w = workers[static_cast<std::size_t>(to)];
    for (int i = 0; i < n && !w.told_none; ++i) {
      if (auto t = take()) {
        TileBuffer m;
        m.Put<std::uint64_t>(section);
        m.Put<std::uint64_t>(*t);
        SendBytes(to, kTile, m.bytes());
        w.held[*t] = std::chrono::steady_clock::now();
      } else {
        SendBytes(to, kNone, "");
        w.told_none = true;
      }
    }
  };
  const auto record = [&](std::size_t t, TileBuffer b) {
    (*results)[t] = b.bytes();
    store(t, &b);
    ++received;
  };
  for (;;) {
    bool idle = true;
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (flag) {
      idle = false;
      TileBuffer m(ReceiveBytes(st));
      const auto sec = m.Get<std::uint64_t>();
      if (sec != section)
        cluster::Abort("magpend: rank " + std::to_string(st.MPI_SOURCE) +
                           " is at another tiled section than rank 0 (" + std::to_string(sec) +
                           " vs " + std::to_string(section) + "); the ranks diverged",
                       1);
      if (st.MPI_TAG == kRequest) {
        workers[static_cast<std::size_t>(st.MPI_SOURCE)].joined = true;
        hand_out(st.MPI_SOURCE, m.Get<int>());
      } else if (st.MPI_TAG == kResult) {
        const auto t = static_cast<std::size_t>(m.Get<std::uint64_t>());
        const int kind = m.Get<int>();
        workers[static_cast<std::size_t>(st.MPI_SOURCE)].held.erase(t);
        std::string rest = m.Rest();
        if (kind != 0) {
          if (kind != 3) errors->push_back({t, kind, rest});
          stop.store(true);
          ++received;
        } else {
          record(t, TileBuffer(std::move(rest)));
          Count(st.MPI_SOURCE);
        }
        hand_out(st.MPI_SOURCE, 1);
      }
    }
    {
      std::lock_guard lock(local.mutex);
      for (auto& [t, b] : local.finished) {
        idle = false;
        const bool failed = std::any_of(local.errors.begin(), local.errors.end(),
                                        [t = t](const TileError& e) { return e.tile == t; });
        if (failed) {
          ++received;
        } else {
          record(t, std::move(b));
          Count(0);
        }
        if (auto more = take()) local.queue.push_back(*more);
      }
      local.finished.clear();
      for (const TileError& e : local.errors)
        if (e.kind != 3) errors->push_back(e);
      local.errors.clear();
      if (stop.load() || next >= count) local.closed = true;
    }
    // Done when every tile handed out came back and nobody holds one.
    bool all_told = true;
    for (int r = 1; r < size; ++r) {
      const Worker& w = workers[static_cast<std::size_t>(r)];
      all_told = all_told && w.told_none && w.held.empty();
    }
    if (all_told && received == next) break;
    if (idle) {
      const auto now = std::chrono::steady_clock::now();
      for (int r = 1; r < size; ++r)
        if (!workers[static_cast<std::size_t>(r)].joined &&
            std::chrono::duration<double>(now - section_start).count() > timeout)
          cluster::Abort("magpend: rank " + std::to_string(r) + " (host " +
                             hosts[static_cast<std::size_t>(r)] + ") did not join tiled section " +
                             std::to_string(section) + " within " +
                             std::to_string(static_cast<long>(timeout)) +
                             " s (MAGPEND_MPI_TIMEOUT_S); the run is stopped",
                         1);
      for (int r = 1; r < size; ++r)
        for (const auto& [t, since] : workers[static_cast<std::size_t>(r)].held)
          if (std::chrono::duration<double>(now - since).count() > timeout)
            cluster::Abort("magpend: rank " + std::to_string(r) + " (host " +
                               hosts[static_cast<std::size_t>(r)] + ") sent no result for tile " +
                               std::to_string(t) + " of " + std::to_string(count) + " within " +
                               std::to_string(static_cast<long>(timeout)) +
                               " s (MAGPEND_MPI_TIMEOUT_S); the run is stopped",
                           1);
      Pause();
    }
  }
  {
    std::lock_guard lock(local.mutex);
    local.closed = true;
  }
  for (auto& th : pool) th.join();
}

void Worker(int threads, const TileCompute& compute) {
  std::atomic<bool> stop{false};
  LocalWork local;
  const int n_threads = ThreadsPerRank(threads);
  {
    TileBuffer m;
    m.Put<std::uint64_t>(section);
    m.Put<int>(n_threads + 1);  // one queued beyond the threads: none waits for the next tile
    SendBytes(0, kRequest, m.bytes());
  }
  std::vector<std::thread> pool;
  for (int i = 0; i < n_threads; ++i)
    pool.emplace_back(ComputeLoop, &local, std::cref(compute), &stop);
  bool none = false, faulted = false;
  int in_flight = 0;  // tiles received and not yet sent back
  for (;;) {
    bool idle = true;
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (flag && (st.MPI_TAG == kTile || st.MPI_TAG == kNone)) {
      idle = false;
      TileBuffer m(ReceiveBytes(st));
      if (st.MPI_TAG == kNone) {
        none = true;
      } else {
        if (!faulted) MaybeFault(), faulted = true;
        m.Get<std::uint64_t>();
        const auto t = static_cast<std::size_t>(m.Get<std::uint64_t>());
        std::lock_guard lock(local.mutex);
        local.queue.push_back(t);
        ++in_flight;
      }
    }
    {
      std::lock_guard lock(local.mutex);
      for (auto& [t, b] : local.finished) {
        idle = false;
        const auto e = std::find_if(local.errors.begin(), local.errors.end(),
                                    [t = t](const TileError& x) { return x.tile == t; });
        SendBytes(0, kResult, PackResult(t, b, e != local.errors.end() ? &*e : nullptr));
        --in_flight;
      }
      local.finished.clear();
      if (none) local.closed = true;
    }
    if (none && in_flight == 0) break;
    if (idle) Pause();
  }
  for (auto& th : pool) th.join();
}

// All results and errors in one message: per tile its bytes; then the errors.
std::string PackAll(const std::vector<std::string>& results, const std::vector<TileError>& errors) {
  TileBuffer m;
  for (const std::string& r : results) {
    m.Put<std::uint64_t>(r.size());
    m.bytes().append(r);
  }
  m.Put<std::uint64_t>(errors.size());
  for (const TileError& e : errors) {
    m.Put<std::uint64_t>(e.tile);
    m.Put<int>(e.kind);
    m.Put<std::uint64_t>(e.message.size());
    m.bytes().append(e.message);
  }
  return m.bytes();
}

}  // namespace

namespace cluster {

void Init(int* argc, char*** argv) {
  if (!LaunchedAsRank()) return;
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  started = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  char name[MPI_MAX_PROCESSOR_NAME] = {0};
  int len = 0;
  MPI_Get_processor_name(name, &len);
  std::vector<char> all(static_cast<std::size_t>(size) * MPI_MAX_PROCESSOR_NAME, '\0');
  MPI_Allgather(name, MPI_MAX_PROCESSOR_NAME, MPI_CHAR, all.data(), MPI_MAX_PROCESSOR_NAME,
                MPI_CHAR, MPI_COMM_WORLD);
  for (int r = 0; r < size; ++r) hosts.emplace_back(all.data() + r * MPI_MAX_PROCESSOR_NAME);
}

void Finalize() {
  if (started) MPI_Finalize();
  started = false;
}

int Rank() { return rank; }
int Size() { return size; }

const std::vector<std::string>& Hosts() {
  if (hosts.empty()) hosts.push_back(ThisHost());
  return hosts;
}

std::string Library() {
  char v[MPI_MAX_LIBRARY_VERSION_STRING] = {0};
  int len = 0;
  MPI_Get_library_version(v, &len);
  std::string s(v, static_cast<std::size_t>(len));
  if (const auto nl = s.find_first_of("\n,"); nl != std::string::npos) s.resize(nl);
  return s;
}

std::vector<long> TakeTileCounts() { return std::exchange(tile_counts, {}); }

void SetDistributing(bool on) { distributing = on && size > 1; }
bool Distributing() { return distributing; }

void Barrier() {
  if (size <= 1) return;
  MPI_Request r;
  MPI_Ibarrier(MPI_COMM_WORLD, &r);
  WaitPolling(&r);
}

int FromRankZero(int value) {
  if (size <= 1) return value;
  MPI_Request r;
  MPI_Ibcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD, &r);
  WaitPolling(&r);
  return value;
}

std::string TextFromRankZero(const std::string& text) {
  if (size <= 1) return text;
  std::string out = text;
  out.resize(static_cast<std::size_t>(FromRankZero(static_cast<int>(text.size()))));
  if (out.empty()) return out;
  MPI_Request r;
  MPI_Ibcast(out.data(), static_cast<int>(out.size()), MPI_CHAR, 0, MPI_COMM_WORLD, &r);
  WaitPolling(&r);
  return out;
}

int MinOverRanks(int value) {
  if (size <= 1) return value;
  int least = value;
  MPI_Request r;
  MPI_Iallreduce(&value, &least, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD, &r);
  WaitPolling(&r);
  return least;
}

void Abort(const std::string& message, int code) {
  std::cerr << message << std::endl;
  if (started) MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);
}

}  // namespace cluster

int TileThreads(int threads) {
  if (distributing && size > 1) return ThreadsPerRank(threads);
  return threads > 0 ? threads : DefaultThreads();
}

void RunDistributedTiles(std::size_t count, int threads, const TileCompute& compute,
                         const TileStore& store) {
  if (!distributing || size <= 1) return RunLocal(count, threads, compute, store);
  if (count == 0) return;
  ++section;
  std::vector<std::string> results(count);
  std::vector<TileError> errors;
  std::string all;
  if (rank == 0) {
    Master(count, threads, compute, store, &results, &errors);
    all = PackAll(results, errors);
  } else {
    Worker(threads, compute);
  }
  Broadcast(&all);
  TileBuffer m(std::move(all));
  for (std::size_t t = 0; t < count; ++t) results[t] = m.GetBytes(m.Get<std::uint64_t>());
  errors.clear();
  for (auto n = m.Get<std::uint64_t>(); n > 0; --n) {
    TileError e;
    e.tile = m.Get<std::uint64_t>();
    e.kind = m.Get<int>();
    e.message = m.GetBytes(m.Get<std::uint64_t>());
    errors.push_back(std::move(e));
  }
  if (!errors.empty())
    Rethrow(
        *std::min_element(errors.begin(), errors.end(),
                          [](const TileError& a, const TileError& b) { return a.tile < b.tile; }));
  if (rank != 0)  // rank 0 stored each result as it came
    for (std::size_t t = 0; t < count; ++t) {
      TileBuffer b(std::move(results[t]));
      store(t, &b);
    }
}

#endif  // MAGPEND_HAVE_MPI

}  // namespace magpend
