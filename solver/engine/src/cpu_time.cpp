#include "tbmdem/engine/cpu_time.hpp"

#include <time.h>  // clock_gettime, CLOCK_PROCESS_CPUTIME_ID (POSIX)

#include <stdexcept>

namespace tbmdem::dem {

double process_cpu_seconds() {
  timespec t{};
  if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t) != 0)  // a zero cost would win every Pareto front
    throw std::runtime_error("the process CPU clock (CLOCK_PROCESS_CPUTIME_ID) cannot be read on this system.");
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

}  // namespace tbmdem::dem
