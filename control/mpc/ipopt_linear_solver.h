#pragma once
// Ipopt's linear solver as our sparse LDL^T (control/linalg/sparse_ldlt.h) instead of MUMPS.
//
// Debian's Ipopt 3.11 loads HSL's MA27 at run time through its HSL loader; LSL_setMA27 hands it
// four functions with MA27's Fortran interface instead, so `linear_solver ma27` runs ours.
// The factor lives in the arrays Ipopt's Ma27TSolverInterface owns and keeps between calls:
// the pivot order in IKEEP (chosen from the first matrix's values, replaced when a later
// matrix fails a pivot test), the factor in IW (integers) and A (values after the matrix
// entries), so any number of Ipopt applications and threads can use it. A per-thread cache of
// the symbolic structure, matched by the full pattern and order (never by address), spares
// its rebuild on every factorization.

#include <IpOptionsList.hpp>

namespace auvsim {

// Registers the functions with Ipopt (process-wide, idempotent).
void RegisterLdltWithIpopt();
// Registers, and sets the options that make `options`' application use it.
void UseLdltLinearSolver(Ipopt::OptionsList& options);

}  // namespace auvsim
