#pragma once
// CHOLMOD 3 (SuiteSparse 5, Debian 12) opens the OpenMP teams of its supernodal factorization
// with a fixed four threads (num_threads(4)), whatever OMP_NUM_THREADS says. On two cores, or
// beside a sweep's other runs, those threads wait on each other and the factorization takes
// twice as long or more (bench/solver/README.md, "CHOLMOD's OpenMP teams"). While one of these
// is alive, the calling thread's teams are dynamic: libgomp then bounds every team by
// nthreads-var (OMP_NUM_THREADS, or the cores) less the machine's load, so CHOLMOD takes what a
// run was given and no more. Its parallel loops write disjoint entries: the factor does not
// depend on the team's size.
#include <omp.h>

namespace tendril {

class BoundedOpenMpTeams {
 public:
  BoundedOpenMpTeams() : dynamic_(omp_get_dynamic()) { omp_set_dynamic(1); }
  ~BoundedOpenMpTeams() { omp_set_dynamic(dynamic_); }
  BoundedOpenMpTeams(const BoundedOpenMpTeams&) = delete;
  BoundedOpenMpTeams& operator=(const BoundedOpenMpTeams&) = delete;

 private:
  int dynamic_;
};

}  // namespace tendril
