#include "tbmdem/dem/cpu_time.hpp"

#include <ctime>

namespace tbmdem::dem {

double process_cpu_seconds() {
  timespec t{};
  if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t) != 0) return 0.0;  // no such clock: no CPU time reported
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

}  // namespace tbmdem::dem
