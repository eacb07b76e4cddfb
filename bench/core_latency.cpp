// dilatant-core-latency: how long a cache line takes to travel from one CPU to
// another and back (two threads pinned to CPUs A and B pass a counter in one line).
// On a VM the two vCPUs may sit on different dies of the host, and every line the
// force tasks of one thread write and the other's read (the rows of the particles at
// a task boundary, the shared blocks) pays this: bench/compare_workloads.sh reports it
// with the 2-thread ratios.
//
//   dilatant-core-latency [A B [round trips]]     (default 0 1 200000)
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

namespace {

bool pin_to(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}

int parse(const char* text, const char* what, long lo) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < lo || v > 1'000'000'000) {
    std::fprintf(stderr, "dilatant-core-latency: %s: '%s' is not a whole number >= %ld\n", what, text, lo);
    std::exit(2);
  }
  return static_cast<int>(v);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 1 && argc != 3 && argc != 4) {
    std::fprintf(stderr, "usage: dilatant-core-latency [A B [round trips]]\n");
    return 2;
  }
  const int a = argc > 1 ? parse(argv[1], "CPU A", 0) : 0;
  const int b = argc > 1 ? parse(argv[2], "CPU B", 0) : 1;
  const int trips = argc > 3 ? parse(argv[3], "round trips", 1) : 200000;
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  sched_getaffinity(0, sizeof allowed, &allowed);
  for (int cpu : {a, b})
    if (cpu >= CPU_SETSIZE || !CPU_ISSET(cpu, &allowed)) {
      std::fprintf(stderr, "dilatant-core-latency: this process may not run on CPU %d (see nproc, taskset -p $$)\n", cpu);
      return 1;
    }
  if (a == b) {
    std::fprintf(stderr, "dilatant-core-latency: two different CPUs are needed (got %d twice)\n", a);
    return 2;
  }
  alignas(64) static std::atomic<long> line{0};
  bool pinned_b = false;
  std::thread partner([&] {
    pinned_b = pin_to(b);
    for (long i = 0; i < trips; ++i) {
      while (line.load(std::memory_order_acquire) != 2 * i + 1) {
      }
      line.store(2 * i + 2, std::memory_order_release);
    }
  });
  if (!pin_to(a)) {
    std::fprintf(stderr, "dilatant-core-latency: cannot run on CPU %d\n", a);
    std::exit(1);
  }
  const auto start = std::chrono::steady_clock::now();
  for (long i = 0; i < trips; ++i) {
    line.store(2 * i + 1, std::memory_order_release);
    while (line.load(std::memory_order_acquire) != 2 * i + 2) {
    }
  }
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count() / trips;
  partner.join();
  if (!pinned_b) {
    std::fprintf(stderr, "dilatant-core-latency: cannot run on CPU %d\n", b);
    return 1;
  }
  std::printf("CPU %d -> CPU %d -> CPU %d: %.1f ns a round trip, %.1f ns one way\n", a, b, a, ns, ns / 2);
}
