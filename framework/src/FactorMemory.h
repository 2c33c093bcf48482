#pragma once
// Where SuiteSparse (CHOLMOD, UMFPACK) takes its memory from (FactorMemory.cpp). Private to the framework.

namespace dec {

// Points SuiteSparse's allocator at the factor memory cache (factorMemory() in LinearAlgebra.h).
// Called before each factorization; the first call does it, before SuiteSparse allocates anything
// the framework asked for.
void routeFactorMemoryThroughCache();

}  // namespace dec
