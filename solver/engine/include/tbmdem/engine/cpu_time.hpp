#pragma once
// The CPU time a run costs, beside its wall time: the sum over all of the process's
// threads, so it measures the work done whatever else the machine is running (a wall
// time on a shared machine carries the other jobs' load). For a run on T threads it is
// about T × the wall time on an idle machine (plus the workers' short spin-waits).

namespace tbmdem::dem {

/// CPU seconds used by the whole process so far (all threads): POSIX
/// CLOCK_PROCESS_CPUTIME_ID. Differences of it time a piece of work that runs alone
/// in the process (a study's runs, one after the other).
double process_cpu_seconds();

}  // namespace tbmdem::dem
