/*
 * filter_input.h -- a filter input stream held in memory as 5-s cycles, for
 * the host tools of bench/filter (bench_filter, dump_raw).  Host code: uses
 * malloc and stdio, not firmware.
 *
 * A mission comes either from a stream file (docs/filter_inputs.md, read and
 * converted by the stream library, stream/) or from fi_synthetic(): a turning aircraft at
 * 42.5 N with four satellites, so that the tools run standalone.  Everything
 * is converted to the filter's types (igi_real) at load time, so that the
 * conversion is never inside a timed region.
 */
#ifndef IGI_BENCH_FILTER_INPUT_H
#define IGI_BENCH_FILTER_INPUT_H

#include <stddef.h>

#include "igi/filter.h"
#include "igi_stream/convert.h"

/* One scalar GPS measurement of a cycle (pr or prr record). */
typedef stream_meas fi_meas;

/* One filter cycle: its INS steps, the time update, then its measurements. */
typedef struct fi_cycle {
    size_t ins_first, n_ins;       /* into fi_mission.ins  */
    size_t meas_first, n_meas;     /* into fi_mission.meas */
    double t_s;                    /* time of the tu record */
    double dt_s;                   /* sum of the steps' dt  */
} fi_cycle;

typedef struct fi_mission {
    char source[256];              /* stream path, or "synthetic" */
    char note[512];                /* the stream's leading comment lines, "; "-joined */
    int have_hint;                 /* a design record was present */
    char hint_design;              /* 'A', 'B' or 'C' */
    igi_linearization hint_lin;
    igi_nav_state nav0;            /* the init record */
    igi_ins_sample *ins;
    size_t n_ins;
    fi_meas *meas;
    size_t n_meas;
    fi_cycle *cyc;
    size_t n_cyc;
    size_t dropped;                /* records outside any complete cycle */
} fi_mission;

/* Read a stream file into m (cycles end at each tu; INS steps after the
 * last tu and measurements before the first are dropped and counted).
 * Returns 0, or -1 with a message in msg. */
int fi_load_stream(const char *path, fi_mission *m, char *msg, size_t msg_len);

/* Build n_cycles synthetic 5-s cycles (50 INS steps of 0.1 s, tu, 4 pr and
 * 4 prr interleaved per satellite): a 30-deg-bank turn at 42.5 N, 71 W,
 * 23335 ft, 819 ft/s, INS errors growing linearly, four satellites, noisy
 * measured-minus-computed differences.  Returns 0, or -1 (n_cycles < 1 or
 * out of memory). */
int fi_synthetic(fi_mission *m, size_t n_cycles);

/* Release the arrays of m (safe on a zeroed or freed mission). */
void fi_free(fi_mission *m);


#endif /* IGI_BENCH_FILTER_INPUT_H */
