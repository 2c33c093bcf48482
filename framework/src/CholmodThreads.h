#pragma once
// How CHOLMOD's OpenMP parallel regions are run (CholmodThreads.cpp). Private to the framework.

namespace dec {

// CHOLMOD 3 asks for a fixed four OpenMP threads in its supernodal factorization (a compile-time
// constant that overrides OMP_NUM_THREADS). Where the calling thread may use fewer than four, this
// turns OpenMP parallelism off, leaving any to the BLAS, and CHOLMOD's regions then run inline on
// the calling thread. Called before each factorization; does nothing without an OpenMP runtime.
void keepCholmodWithinOpenMPThreads();

}  // namespace dec
