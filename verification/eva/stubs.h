/*
 * stubs.h -- what Eva is told instead of code, force-included (cpp
 * -include) in front of every firmware source and the driver by
 * tools/eva/eva.py.  Two things, both documented in docs/verification.md
 * ("Proof of absence of run-time errors (Frama-C Eva)", "Assumptions"):
 *
 * - signbit: C99's <math.h> macro, which Frama-C 25's libc does not
 *   declare.  Here a function with a contract: 0 for x > 0, nonzero for
 *   x < 0, either for a zero (the analysis does not tell -0 from +0) --
 *   an over-approximation of the real macro.
 * - igi__not_a_number (filter_check.c): the library's one deliberate NaN,
 *   the "no value" of a fault record (igi_config_fault.value, .limit).
 *   Eva runs with every non-finite float an alarm, so the analysis is told
 *   (-eva-use-spec) that it returns some finite float, a stand-in, and
 *   touches nothing: the value is only ever passed to igi__fault and
 *   stored in the caller's fault record, never computed with (grep
 *   igi__not_a_number in firmware/src), so whatever it is cannot cause a
 *   run-time error in the library; a NaN stand-in would only make an alarm
 *   of each copy of it.
 */
#ifndef IGI_EVA_STUBS_H
#define IGI_EVA_STUBS_H

#include <math.h>

#include "igi/config.h"

/*@ assigns \result \from x;
    ensures positive: x > 0.0 ==> \result == 0;
    ensures negative: x < 0.0 ==> \result != 0;
*/
int igi_eva_signbit(double x);
#undef signbit
#define signbit(x) igi_eva_signbit((double)(x))

/*@ assigns \result \from \nothing;
    ensures stand_in: \is_finite(\result);
*/
igi_real igi__not_a_number(void);

#endif /* IGI_EVA_STUBS_H */
