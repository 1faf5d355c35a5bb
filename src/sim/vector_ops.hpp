#pragma once
// Private: faster implementations of the serial N_Vector's hot operations.
//
// Debian 12's SUNDIALS 6.4.1 is compiled without optimisation (its disassembly loads and stores
// every variable of N_VLinearCombination_Serial from the stack: about 28 instructions per
// element and vector). On paper case 2 that one operation was two thirds of
// ARKODE's own work. SUNDIALS reaches a vector's operations through its table of function
// pointers, the interface it offers for user vectors; sepdyn points the operations its solvers
// use per step at these, which do the same arithmetic in plain loops, in the same order but for
// one deliberate change (linear_combination takes a unit-coefficient term first).

#include <nvector/nvector_serial.h>

namespace sepdyn::detail {

/// Replaces v's linear sum, scaling, absolute value, inverse, constant addition, weighted RMS norm
/// (and its local square sum), fused linear combination, scale-add-multi, constant fill and
/// vector-array scaling. Clones of v (all the solvers' vectors) inherit the table.
void use_compiled_vector_ops(N_Vector v);

}  // namespace sepdyn::detail
